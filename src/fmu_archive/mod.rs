//! The FMU archive: the zip layout of FMI 2.0 §2.4 (`modelDescription.xml`,
//! `binaries/linux64/<Id>.so`, `documentation/index.html`, `model.png`, `resources/…`), the
//! documentation page and the icon. Used by `packaging` for the shipped catalog and by the
//! `robofmu` tool for generated robots; written to a temporary file and renamed, so an error
//! never leaves a half-written FMU behind.

pub mod documentation;
pub mod icon;

use crate::fmi2::catalog::FmuEntry;
use std::io::Write;
use std::path::{Path, PathBuf};

/// A file under the FMU's `resources/` folder: path relative to it, and its bytes.
pub struct Resource {
    pub path: String,
    pub bytes: Vec<u8>,
}

/// Writes `<out>/<Id>.fmu` for entry `e` with model description `xml`, FMU binary `lib` and
/// `resources`; returns its path.
pub fn write_fmu(
    out: &Path,
    e: &FmuEntry,
    xml: &str,
    lib: &[u8],
    resources: &[Resource],
) -> Result<PathBuf, String> {
    let id = &e.interface.model_identifier;
    write_fmu_to(&out.join(format!("{id}.fmu")), e, xml, lib, resources)
}

/// As [`write_fmu`], to the file `path`.
pub fn write_fmu_to(
    path: &Path,
    e: &FmuEntry,
    xml: &str,
    lib: &[u8],
    resources: &[Resource],
) -> Result<PathBuf, String> {
    let id = &e.interface.model_identifier;
    let html = documentation::page(e, xml);
    let png = icon::draw(e)?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = path
        .file_name()
        .ok_or_else(|| format!("{}: not a file name", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.partial",
        file_name.to_string_lossy(),
        std::process::id()
    ));
    let written = (|| -> Result<(), String> {
        let file =
            std::fs::File::create(&tmp).map_err(|err| format!("{}: {err}", tmp.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        let mut add = |name: &str, data: &[u8], mode: u32| -> Result<(), String> {
            zip.start_file(name, opts.unix_permissions(mode))
                .map_err(|err| format!("{name}: {err}"))?;
            zip.write_all(data).map_err(|err| format!("{name}: {err}"))
        };
        add("modelDescription.xml", xml.as_bytes(), 0o644)?;
        add(&format!("binaries/linux64/{id}.so"), lib, 0o755)?;
        add("documentation/index.html", html.as_bytes(), 0o644)?;
        add("model.png", &png, 0o644)?;
        for r in resources {
            add(&format!("resources/{}", r.path), &r.bytes, 0o644)?;
        }
        zip.finish()
            .map_err(|err| format!("{}: {err}", path.display()))?;
        Ok(())
    })();
    if let Err(err) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(err);
    }
    std::fs::rename(&tmp, path).map_err(|err| {
        let _ = std::fs::remove_file(&tmp);
        format!("{}: {err}", path.display())
    })?;
    Ok(path.to_path_buf())
}
