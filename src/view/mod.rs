//! The 3D view of a run: one self-contained HTML page that plays a recorded run of a robot
//! FMU in a browser (three.js, embedded), or shows it still at its start state.
//!
//! The FMU names its model (the GUID of its modelDescription.xml, looked up in
//! [`crate::catalog`]) and so its geometry; the run's CSV holds outputs, which the model maps
//! back to the state it draws (`Model::scene_outputs`, `state_from_outputs`, `scene`).

mod run;

use crate::cosim::interface::{Kind, Slot};
use crate::cosim::{Scene, Shape, Unit};
use crate::fmi2::catalog::{find, FmuEntry};
use base64::Engine;
use run::{frame_indices, Run};
use serde::Serialize;
use std::io::Read;
use std::path::Path;

/// The pinned three.js the pages embed (packaging/vendor-three.sh fetches it from npm).
pub const THREE_VERSION: &str = "0.170.0";
const THREE: &str = include_str!("vendor/three.module.min.js");
const ORBIT_CONTROLS: &str = include_str!("vendor/OrbitControls.js");
const STL_LOADER: &str = include_str!("vendor/STLLoader.js");
const THREE_LICENCE: &str = include_str!("vendor/LICENSE");
const TEMPLATE: &str = include_str!("page.html");
const VIEWER: &str = include_str!("viewer.js");

/// Choices of a view.
#[derive(Debug, Clone)]
pub struct ViewOptions {
    /// The column shown as text beside the time (default: the first output of the FMU that
    /// the run recorded).
    pub output: Option<String>,
    /// Parameters that differ from the FMU's start values (name, value), as the run had them.
    pub set: Vec<(String, f64)>,
    /// At most this many samples become frames, evenly spread (the first and last kept):
    /// the page stays small for long runs.
    pub max_frames: usize,
}

impl Default for ViewOptions {
    fn default() -> Self {
        ViewOptions {
            output: None,
            set: Vec::new(),
            max_frames: 3000,
        }
    }
}

/// Why a view cannot be made; the message names what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum ViewError {
    /// The FMU file: unreadable, not a zip, no modelDescription.xml, a GUID of no model here.
    Fmu(String),
    /// The CSV text is malformed.
    Csv(String),
    /// The run has no samples.
    EmptyRun(String),
    /// Columns the drawing needs that the run lacks.
    MissingColumns(Vec<String>),
    /// Columns that name no variable of the FMU: a run of another FMU.
    ForeignColumns { fmu: String, columns: Vec<String> },
    /// The model refused a parameter or a sample.
    Model(String),
}

impl std::fmt::Display for ViewError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ViewError::Fmu(m) => write!(f, "FMU: {m}"),
            ViewError::Csv(m) => write!(f, "CSV: {m}"),
            ViewError::EmptyRun(m) => write!(f, "empty run: {m}"),
            ViewError::MissingColumns(c) => write!(
                f,
                "the run lacks the column(s) the view needs: {} (record these outputs, e.g. \
                 all outputs, the default of fmpy.simulate_fmu)",
                c.join(", ")
            ),
            ViewError::ForeignColumns { fmu, columns } => write!(
                f,
                "column(s) {} name no variable of {fmu}: is this a run of another FMU?",
                columns.join(", ")
            ),
            ViewError::Model(m) => write!(f, "model: {m}"),
        }
    }
}

impl std::error::Error for ViewError {}

/// The page playing the run `csv_text` of the FMU `fmu_zip`.
pub fn page(fmu_zip: &Path, csv_text: &str, opts: &ViewOptions) -> Result<String, ViewError> {
    let fmu = FmuFile::open(fmu_zip)?;
    let entry = fmu.entry()?;
    let run = Run::parse(csv_text)?;
    let id = &entry.interface.model_identifier;
    let foreign: Vec<String> = run
        .names
        .iter()
        .filter(|n| *n != "time" && entry.interface.value_reference(n).is_none())
        .cloned()
        .collect();
    if !foreign.is_empty() {
        return Err(ViewError::ForeignColumns {
            fmu: id.clone(),
            columns: foreign,
        });
    }
    let mut unit = entry.instantiate();
    apply_parameters(unit.as_mut(), &opts.set)?;
    let out_names = output_names(entry);
    let needed = unit.scene_outputs().map_err(ViewError::Model)?;
    let missing: Vec<String> = needed
        .iter()
        .map(|&k| out_names[k].to_string())
        .filter(|n| run.column(n).is_none())
        .collect();
    if !missing.is_empty() {
        return Err(ViewError::MissingColumns(missing));
    }
    // Output k of the model comes from this CSV column, where the run recorded it.
    let source: Vec<Option<usize>> = out_names.iter().map(|n| run.column(n)).collect();
    let shown = match &opts.output {
        Some(name) => Some(run.column(name).ok_or_else(|| {
            ViewError::MissingColumns(vec![format!("{name} (asked for with --output)")])
        })?),
        None => out_names.iter().find_map(|n| run.column(n)),
    };
    let indices = frame_indices(run.len(), opts.max_frames);
    let mut frames = Frames::default();
    let mut y = vec![f64::NAN; out_names.len()];
    for &k in &indices {
        for (slot, src) in y.iter_mut().zip(&source) {
            *slot = src.map_or(f64::NAN, |c| run.columns[c][k]);
        }
        let t = run.columns[run.time][k];
        if let Some(&bad) = needed.iter().find(|&&o| !y[o].is_finite()) {
            return Err(ViewError::Model(format!(
                "{} = {} at t = {t}: not finite",
                out_names[bad], y[bad]
            )));
        }
        let scene = unit
            .scene_from_outputs(&y)
            .map_err(|e| ViewError::Model(format!("at t = {t}: {e}")))?;
        frames.push(t, &scene)?;
    }
    let output = shown.map(|c| Output {
        name: run.names[c].clone(),
        unit: unit_of(entry, &run.names[c]),
        values: indices.iter().map(|&k| run.columns[c][k]).collect(),
    });
    let heading = format!("{id}: {} samples, {} frames", run.len(), indices.len());
    assemble(entry, frames, output, &heading, &mut |f| fmu.resource(f))
}

/// The page showing the FMU `entry` still at its start state (the FMU documentation's
/// view); `resource` reads a mesh file of the FMU's `resources/`. None for an FMU whose
/// drawing does not move (controllers, trajectories).
pub fn still_page(
    entry: &FmuEntry,
    resource: &mut dyn FnMut(&str) -> Result<Vec<u8>, ViewError>,
) -> Result<Option<String>, ViewError> {
    let mut unit = entry.instantiate();
    if unit.scene_outputs().map_err(ViewError::Model)?.is_empty() {
        return Ok(None);
    }
    let scene = unit.scene().map_err(ViewError::Model)?;
    let mut frames = Frames::default();
    frames.push(0.0, &scene)?;
    let id = &entry.interface.model_identifier;
    let heading = format!("{id} at its start state");
    assemble(entry, frames, None, &heading, resource).map(Some)
}

/// `still_page` as an HTML fragment for the documentation page (an iframe whose document
/// is the page itself, so index.html stays one file); empty where there is none.
pub fn documentation_fragment(entry: &FmuEntry) -> Result<String, ViewError> {
    let no_files = &mut |f: &str| -> Result<Vec<u8>, ViewError> {
        Err(ViewError::Fmu(format!(
            "resources/{f}: the documentation view has no access to mesh files"
        )))
    };
    Ok(match still_page(entry, no_files)? {
        None => String::new(),
        Some(p) => format!(
            "<h2>3D view</h2>\n<p>At the start state; drag to orbit, wheel to zoom. \
             <code>robofmu view RUN.csv --fmu {}.fmu</code> plays a run.</p>\n\
             <iframe title=\"3D view\" width=\"720\" height=\"480\" style=\"border:1px solid #bbb\" \
             srcdoc=\"{}\"></iframe>\n",
            entry.interface.model_identifier,
            p.replace('&', "&amp;").replace('"', "&quot;")
        ),
    })
}

fn apply_parameters(unit: &mut dyn Unit, set: &[(String, f64)]) -> Result<(), ViewError> {
    let iface = unit.interface().clone();
    for (name, value) in set {
        let vr = iface
            .value_reference(name)
            .ok_or_else(|| ViewError::Model(format!("no parameter {name}")))?;
        unit.set_real(vr as usize, *value)
            .map_err(|e| ViewError::Model(format!("{name} = {value}: {e}")))?;
    }
    Ok(())
}

/// Output names in output order (index k = `Slot::Output(k)`).
fn output_names(entry: &FmuEntry) -> Vec<&str> {
    let mut names = vec![""; entry.interface.n_outputs];
    for v in &entry.interface.variables {
        if let Slot::Output(k) = v.slot {
            names[k] = &v.name;
        }
    }
    names
}

fn unit_of(entry: &FmuEntry, name: &str) -> Option<String> {
    let vr = entry.interface.value_reference(name)?;
    match &entry.interface.variables[vr as usize].kind {
        Kind::Real { unit, .. } => unit.map(|u| u.to_string()),
        _ => None,
    }
}

/// An FMU file opened for its model description and resources.
struct FmuFile {
    path: String,
    zip: std::cell::RefCell<zip::ZipArchive<std::fs::File>>,
}

impl FmuFile {
    fn open(path: &Path) -> Result<FmuFile, ViewError> {
        let p = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| ViewError::Fmu(format!("{p}: {e}")))?;
        let zip = zip::ZipArchive::new(file)
            .map_err(|e| ViewError::Fmu(format!("{p}: not an FMU (zip) file: {e}")))?;
        Ok(FmuFile {
            path: p,
            zip: std::cell::RefCell::new(zip),
        })
    }

    fn read(&self, name: &str) -> Result<Vec<u8>, ViewError> {
        let mut zip = self.zip.borrow_mut();
        let mut f = zip
            .by_name(name)
            .map_err(|e| ViewError::Fmu(format!("{}: {name}: {e}", self.path)))?;
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes)
            .map_err(|e| ViewError::Fmu(format!("{}: {name}: {e}", self.path)))?;
        Ok(bytes)
    }

    fn resource(&self, file: &str) -> Result<Vec<u8>, ViewError> {
        self.read(&format!("resources/{file}"))
    }

    /// The catalog entry of the GUID in modelDescription.xml.
    fn entry(&self) -> Result<&'static FmuEntry, ViewError> {
        let xml = String::from_utf8(self.read("modelDescription.xml")?)
            .map_err(|e| ViewError::Fmu(format!("{}: modelDescription.xml: {e}", self.path)))?;
        let guid = guid_attribute(&xml).ok_or_else(|| {
            ViewError::Fmu(format!("{}: modelDescription.xml has no guid", self.path))
        })?;
        // A generated FMU (robofmu urdf | dh | flex) is described by its resources, as the
        // binary itself reads them at fmi2Instantiate.
        let found = match find(crate::catalog(), &guid) {
            Some(e) => Some(e),
            None => match self.read(&format!("resources/{}", crate::models::generated::MANIFEST)) {
                Ok(bytes) => Some(
                    crate::fmi2::catalog::generated(&guid, || {
                        crate::models::generated::entry(&bytes)
                    })
                    .map_err(|e| ViewError::Fmu(format!("{}: {e}", self.path)))?,
                ),
                Err(_) => None,
            },
        };
        found.ok_or_else(|| {
            ViewError::Fmu(format!(
                "{}: GUID {guid} is no FMU of this robofmu (built by another version?)",
                self.path
            ))
        })
    }
}

/// The attribute `attr` of the first element `element` (values here need no unescaping:
/// GUIDs, identifiers).
fn attribute(xml: &str, element: &str, attr: &str) -> Option<String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event().ok()? {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)
                if e.name().as_ref() == element =>
            {
                return e
                    .attributes()
                    .flatten()
                    .find(|a| a.key.as_ref() == attr)
                    .map(|a| a.value.to_string());
            }
            quick_xml::events::Event::Eof => return None,
            _ => {}
        }
    }
}

fn guid_attribute(xml: &str) -> Option<String> {
    attribute(xml, "fmiModelDescription", "guid")
}

#[derive(Serialize)]
struct PartKind {
    shape: &'static str,
    color: [u8; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    mesh: Option<String>,
}

#[derive(Serialize)]
struct Output {
    name: String,
    unit: Option<String>,
    values: Vec<f64>,
}

#[derive(Serialize)]
struct Bounds {
    min: [f64; 3],
    max: [f64; 3],
}

/// The frames of a view: the parts (from the first scene), their placements per frame.
#[derive(Default)]
struct Frames {
    parts: Vec<PartKind>,
    notes: Vec<String>,
    times: Vec<f64>,
    /// Per frame and part: position, quaternion (x, y, z, w), size.
    data: Vec<f32>,
    min: [f64; 3],
    max: [f64; 3],
}

impl Frames {
    fn push(&mut self, t: f64, scene: &Scene) -> Result<(), ViewError> {
        if self.times.is_empty() {
            if scene.parts.is_empty() {
                return Err(ViewError::Model("the model draws nothing".into()));
            }
            self.parts = scene
                .parts
                .iter()
                .map(|p| {
                    let (shape, mesh) = match &p.shape {
                        Shape::Cylinder => ("cylinder", None),
                        Shape::Box => ("box", None),
                        Shape::Sphere => ("sphere", None),
                        Shape::Axes => ("axes", None),
                        Shape::Mesh(f) => ("mesh", Some(f.clone())),
                    };
                    PartKind {
                        shape,
                        color: p.color,
                        mesh,
                    }
                })
                .collect();
            self.notes = scene.notes.clone();
            self.min = [f64::MAX; 3];
            self.max = [f64::MIN; 3];
        } else if scene.parts.len() != self.parts.len() {
            return Err(ViewError::Model(format!(
                "at t = {t} the model draws {} parts, at the start {} (a state outside its domain?)",
                scene.parts.len(),
                self.parts.len()
            )));
        }
        for p in &scene.parts {
            let [w, x, y, z] = p.orientation;
            let reach = p.size.iter().fold(0.0, |a: f64, b| a.max(b.abs())) / 2.0;
            for i in 0..3 {
                self.min[i] = self.min[i].min(p.position[i] - reach);
                self.max[i] = self.max[i].max(p.position[i] + reach);
            }
            let quat = [x, y, z, w];
            let vals = p.position.iter().chain(&quat).chain(&p.size);
            self.data.extend(vals.map(|&v| v as f32));
        }
        self.times.push(t);
        Ok(())
    }
}

#[derive(Serialize)]
struct PageData<'a> {
    model: &'a str,
    times: &'a [f64],
    parts: &'a [PartKind],
    /// Base64 of the little-endian f32 placements.
    frames: String,
    bounds: Bounds,
    output: Option<Output>,
    meshes: std::collections::BTreeMap<String, String>,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn assemble(
    entry: &FmuEntry,
    frames: Frames,
    output: Option<Output>,
    heading: &str,
    resource: &mut dyn FnMut(&str) -> Result<Vec<u8>, ViewError>,
) -> Result<String, ViewError> {
    let b64 = base64::engine::general_purpose::STANDARD;
    let mut meshes = std::collections::BTreeMap::new();
    for file in frames.parts.iter().filter_map(|p| p.mesh.as_ref()) {
        if !meshes.contains_key(file) {
            meshes.insert(file.clone(), b64.encode(resource(file)?));
        }
    }
    let bytes: Vec<u8> = frames.data.iter().flat_map(|v| v.to_le_bytes()).collect();
    let data = PageData {
        model: &entry.interface.model_identifier,
        times: &frames.times,
        parts: &frames.parts,
        frames: b64.encode(bytes),
        bounds: Bounds {
            min: frames.min,
            max: frames.max,
        },
        output,
        meshes,
    };
    let json = serde_json::to_string(&data)
        .map_err(|e| ViewError::Model(format!("page data: {e}")))?
        .replace("</", "<\\/");
    let notes: String = frames
        .notes
        .iter()
        .map(|n| format!("<div class=\"note\">{}</div>", escape(n)))
        .collect();
    let title = format!("{} — robofmu view", entry.interface.model_identifier);
    // Small fields first, the large embedded texts last (none of them contains an '@').
    Ok(TEMPLATE
        .replace("@TITLE@", &escape(&title))
        .replace("@HEADING@", &escape(heading))
        .replace("@NOTES@", &notes)
        .replace("@THREE_VERSION@", THREE_VERSION)
        .replace("@LICENCE@", &escape(THREE_LICENCE))
        .replace("@VIEWER@", VIEWER)
        .replace("@ORBIT@", &b64.encode(ORBIT_CONTROLS))
        .replace("@STL@", &b64.encode(STL_LOADER))
        .replace("@THREE@", &b64.encode(THREE))
        .replace("@DATA@", &json))
}

#[cfg(test)]
mod tests;
