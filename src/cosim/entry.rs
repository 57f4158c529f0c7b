//! A model packaged for an importer: its interface, documentation page, identity and a
//! factory of fresh units. The models make these; the FMI layer keys them by GUID
//! (`fmi2::catalog`), so that neither knows the other.

use super::{Described, Driven, Interface, Model, Unit};

/// One FMU's model, before the FMI layer names it with a GUID.
pub struct ModelEntry {
    pub interface: &'static Interface,
    /// HTML fragment for `documentation/index.html`: equations, frames, references.
    pub documentation: String,
    /// The bytes beside the interface that define a generated FMU's model (its resource
    /// description), empty for a shipped one: the GUID hashes them with the interface, so a
    /// binary given the wrong resources for a GUID notices.
    pub identity: Vec<u8>,
    new_unit: Box<dyn Fn() -> Box<dyn Unit> + Send + Sync>,
}

impl ModelEntry {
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

    /// As [`ModelEntry::new`], for a generated FMU whose model is defined by data beside the
    /// interface (`identity`: the bytes of its resource description).
    pub fn with_identity<M: Model>(
        config: M::Config,
        id: &str,
        description: &str,
        documentation: impl Into<String>,
        identity: &[u8],
    ) -> Self {
        let d: &'static Described<M> =
            Box::leak(Box::new(Described::new(config, id, id, description)));
        ModelEntry {
            interface: &d.interface,
            documentation: documentation.into(),
            identity: identity.to_vec(),
            new_unit: Box::new(move || Box::new(Driven::new(d)) as Box<dyn Unit>),
        }
    }

    /// A fresh unit of this model.
    pub fn instantiate(&self) -> Box<dyn Unit> {
        (self.new_unit)()
    }
}
