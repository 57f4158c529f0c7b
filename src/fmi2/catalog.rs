//! The FMUs one binary can instantiate, keyed by GUID: the shipped catalog, compiled in, and
//! generated FMUs, whose robot the binary reads from the FMU's `resources/` at
//! instantiation (see [`super::resources`]).

use super::model_description::guid_of;
use crate::cosim::{Described, Driven, Interface, Model, Unit};
use std::collections::HashMap;
use std::sync::Mutex;

/// One FMU: its interface, GUID and a factory for fresh units.
pub struct FmuEntry {
    pub interface: &'static Interface,
    pub guid: &'static str,
    /// HTML fragment for `documentation/index.html`: equations, frames, references.
    pub documentation: String,
    new_unit: Box<dyn Fn() -> Box<dyn Unit> + Send + Sync>,
}

impl FmuEntry {
    /// Describes model `M` under `config` as FMU `id`. The description lives as long as the
    /// process (a catalog is built once), so units can borrow it without reference counting.
    pub fn new<M: Model>(
        config: M::Config,
        id: &str,
        description: &str,
        documentation: impl Into<String>,
    ) -> Self {
        Self::with_identity::<M>(config, id, description, documentation, &[])
    }

    /// As [`FmuEntry::new`], for a generated FMU whose model is defined by data beside the
    /// interface (`identity`: the bytes of its resource description): the GUID hashes both,
    /// so a binary given the wrong resources for a GUID notices.
    pub fn with_identity<M: Model>(
        config: M::Config,
        id: &str,
        description: &str,
        documentation: impl Into<String>,
        identity: &[u8],
    ) -> Self {
        let name = id;
        let d: &'static Described<M> =
            Box::leak(Box::new(Described::new(config, id, name, description)));
        let guid = match guid_of(&d.interface, identity) {
            Ok(g) => g,
            // Only a unit without an SI definition ends here; the catalog test names it.
            Err(e) => format!("invalid interface: {e}"),
        };
        FmuEntry {
            interface: &d.interface,
            guid: Box::leak(guid.into_boxed_str()),
            documentation: documentation.into(),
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

/// Generated entries built so far in this process, by GUID: a second instance of the same
/// FMU reuses its entry, and the entries stay reachable (not leaked) for the process's life.
static GENERATED: Mutex<Option<HashMap<String, &'static FmuEntry>>> = Mutex::new(None);

/// The generated entry for `guid`, building it with `build` the first time. `build` returns
/// the entry described by the resources; it must have this GUID.
pub fn generated(
    guid: &str,
    build: impl FnOnce() -> Result<FmuEntry, String>,
) -> Result<&'static FmuEntry, String> {
    let mut map = GENERATED.lock().unwrap_or_else(|p| p.into_inner());
    let map = map.get_or_insert_with(HashMap::new);
    if let Some(e) = map.get(guid) {
        return Ok(e);
    }
    let e = build()?;
    if e.guid != guid {
        return Err(format!(
            "the resources describe the FMU with GUID {}, not {guid}: they belong to another FMU or were changed after generation",
            e.guid
        ));
    }
    let e: &'static FmuEntry = Box::leak(Box::new(e));
    map.insert(guid.to_string(), e);
    Ok(e)
}
