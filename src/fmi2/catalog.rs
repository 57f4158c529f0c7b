//! The FMUs one binary can instantiate, keyed by GUID.

use super::model_description::guid_of;
use crate::cosim::{Described, Driven, Interface, Model, Unit};

/// One FMU: its interface, GUID and a factory for fresh units.
pub struct FmuEntry {
    pub interface: &'static Interface,
    pub guid: &'static str,
    /// HTML fragment for `documentation/index.html`: equations, frames, seed references.
    pub documentation: &'static str,
    new_unit: Box<dyn Fn() -> Box<dyn Unit> + Send + Sync>,
}

impl FmuEntry {
    /// Describes model `M` under `config` as FMU `id`. The description lives as long as the
    /// process (a catalog is built once), so units can borrow it without reference counting.
    pub fn new<M: Model>(
        config: M::Config,
        id: &str,
        description: &str,
        documentation: &'static str,
    ) -> Self {
        let name = id;
        let d: &'static Described<M> =
            Box::leak(Box::new(Described::new(config, id, name, description)));
        let guid = match guid_of(&d.interface) {
            Ok(g) => g,
            // Only a unit without an SI definition ends here; the catalog test names it.
            Err(e) => format!("invalid interface: {e}"),
        };
        FmuEntry {
            interface: &d.interface,
            guid: Box::leak(guid.into_boxed_str()),
            documentation,
            new_unit: Box::new(move || Box::new(Driven::new(d)) as Box<dyn Unit>),
        }
    }

    pub fn instantiate(&self) -> Box<dyn Unit> {
        (self.new_unit)()
    }
}

/// Finds the FMU a GUID names.
pub fn find<'a>(catalog: &'a [FmuEntry], guid: &str) -> Option<&'a FmuEntry> {
    catalog.iter().find(|e| e.guid == guid)
}
