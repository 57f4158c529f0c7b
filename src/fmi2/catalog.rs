//! The FMUs one binary can instantiate, keyed by GUID: the shipped catalog, compiled in, and
//! generated FMUs, whose robot the binary reads from the FMU's `resources/` at
//! instantiation (see [`super::resources`]). The entries come from the crate root, which
//! assembles the models; this layer knows none of them.

use super::model_description::guid_of;
use crate::cosim::ModelEntry;
use std::collections::HashMap;
use std::ops::Deref;
use std::path::Path;
use std::sync::Mutex;

/// One FMU: its model and the GUID that names it.
pub struct FmuEntry {
    model: ModelEntry,
    pub guid: &'static str,
}

impl From<ModelEntry> for FmuEntry {
    /// Names a model by the GUID of its interface and identity.
    fn from(model: ModelEntry) -> Self {
        let guid = match guid_of(model.interface, &model.identity) {
            Ok(g) => g,
            // Only a unit without an SI definition ends here; the catalog test names it.
            Err(e) => format!("invalid interface: {e}"),
        };
        FmuEntry {
            model,
            guid: Box::leak(guid.into_boxed_str()),
        }
    }
}

impl Deref for FmuEntry {
    type Target = ModelEntry;
    fn deref(&self) -> &ModelEntry {
        &self.model
    }
}

/// Where `fmi2Instantiate` finds the FMU a GUID names, given by the crate root.
pub struct Source {
    /// The shipped catalog, built once per process.
    pub shipped: fn() -> &'static [FmuEntry],
    /// The generated FMU with this GUID whose resources are in this folder.
    pub generated: fn(&Path, &str) -> Result<&'static FmuEntry, String>,
}

/// Finds the FMU a GUID names.
pub fn find<'a>(catalog: &'a [FmuEntry], guid: &str) -> Option<&'a FmuEntry> {
    catalog.iter().find(|e| e.guid == guid)
}

/// Generated entries built so far in this process, by GUID: a second instance of the same
/// FMU reuses its entry, and the entries stay reachable (not leaked) for the process's life.
static GENERATED: Mutex<Option<HashMap<String, &'static FmuEntry>>> = Mutex::new(None);

/// The generated entry for `guid`, building it with `build` the first time. `build` returns
/// the model described by the resources; it must have this GUID.
pub fn generated(
    guid: &str,
    build: impl FnOnce() -> Result<ModelEntry, String>,
) -> Result<&'static FmuEntry, String> {
    let mut map = GENERATED.lock().unwrap_or_else(|p| p.into_inner());
    let map = map.get_or_insert_with(HashMap::new);
    if let Some(e) = map.get(guid) {
        return Ok(e);
    }
    let e = FmuEntry::from(build()?);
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
