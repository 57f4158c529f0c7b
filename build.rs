//! Embeds the reviewed interface files `modelDescription/<ModelIdentifier>.xml`.
//!
//! The XML is generated from the Rust interface declarations (`packaging regen`) and reviewed
//! like code. This script makes each checked-in file available to the crate as
//! `checked_in::DESCRIPTIONS`, after checking that it is well-formed and that its
//! `modelIdentifier` is its file name. The test `model_descriptions_are_current` and the
//! `packaging` tool then refuse to ship a binary whose interface differs from the reviewed
//! file, so the binary and the XML can never disagree.

use quick_xml::events::Event;
use quick_xml::Reader;
use std::fmt::Write as _;
use std::path::Path;

fn model_identifier(xml: &str) -> Result<String, String> {
    let mut reader = Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) if e.name().as_ref() == "CoSimulation" => {
                for a in e.attributes() {
                    let a = a.map_err(|e| e.to_string())?;
                    if a.key.as_ref() == "modelIdentifier" {
                        return Ok(a.value.to_string());
                    }
                }
                return Err("CoSimulation has no modelIdentifier".into());
            }
            Ok(Event::Eof) => return Err("no CoSimulation element".into()),
            Err(e) => return Err(format!("not well-formed XML: {e}")),
            _ => {}
        }
    }
}

fn main() {
    let dir = Path::new("modelDescription");
    println!("cargo:rerun-if-changed=modelDescription");
    let mut entries = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let path = e.path();
            if path.extension().and_then(|x| x.to_str()) != Some("xml") {
                continue;
            }
            println!("cargo:rerun-if-changed={}", path.display());
            let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
            let xml = std::fs::read_to_string(&path).expect("readable modelDescription file");
            match model_identifier(&xml) {
                Ok(id) if id == stem => {}
                Ok(id) => panic!(
                    "{}: modelIdentifier '{id}' differs from the file name",
                    path.display()
                ),
                Err(e) => panic!("{}: {e}", path.display()),
            }
            let abs = std::fs::canonicalize(&path).unwrap();
            entries.push((stem, abs));
        }
    }
    entries.sort();
    let mut out = String::from(
        "/// Reviewed modelDescription files: (modelIdentifier, XML text).\n\
         pub const DESCRIPTIONS: &[(&str, &str)] = &[\n",
    );
    for (id, path) in &entries {
        writeln!(
            out,
            "    ({id:?}, include_str!({:?})),",
            path.display().to_string()
        )
        .unwrap();
    }
    out.push_str("];\n");
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap()).join("checked_in.rs");
    std::fs::write(dest, out).unwrap();
}
