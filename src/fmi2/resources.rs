//! Where an FMU's `resources/` folder is: from `fmuResourceLocation` (a `file:` URI, FMI 2.0
//! §2.1.6), or, when an importer passes NULL or "" (libcosim does), `../../resources` next to
//! the binary itself (`binaries/<platform>/<id>.so` in the unzipped FMU), found with `dladdr`.

use std::path::PathBuf;

/// The resources folder for `location` (the argument of fmi2Instantiate, if any).
pub fn folder(location: Option<&str>) -> Result<PathBuf, String> {
    match location.map(str::trim) {
        Some(l) if !l.is_empty() => from_uri(l),
        _ => beside_binary(),
    }
}

/// A `file:` URI as a path: `file:///a/b`, `file://localhost/a/b`, `file:/a/b`, with
/// percent escapes decoded. A plain absolute path is accepted too (some importers pass one).
pub fn from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://") {
        let r = r.strip_prefix("localhost").unwrap_or(r);
        if !r.starts_with('/') {
            return Err(format!(
                "fmuResourceLocation '{uri}': a file URI with a host other than localhost is not supported"
            ));
        }
        r
    } else if let Some(r) = uri.strip_prefix("file:") {
        r
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!(
            "fmuResourceLocation '{uri}' is not a file: URI (FMI 2.0 §2.1.6)"
        ));
    };
    let mut bytes = Vec::with_capacity(rest.len());
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' {
            let hex = raw
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("fmuResourceLocation '{uri}': bad percent escape"))?;
            bytes.push(hex);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    let s = String::from_utf8(bytes)
        .map_err(|_| format!("fmuResourceLocation '{uri}' is not UTF-8 after decoding"))?;
    Ok(PathBuf::from(s))
}

/// `../../resources` relative to the shared library that holds this code.
fn beside_binary() -> Result<PathBuf, String> {
    let mut info = libc::Dl_info {
        dli_fname: std::ptr::null(),
        dli_fbase: std::ptr::null_mut(),
        dli_sname: std::ptr::null(),
        dli_saddr: std::ptr::null_mut(),
    };
    let here = beside_binary as *const ();
    // SAFETY: dladdr only reads the address and fills `info`.
    let found = unsafe { libc::dladdr(here as *const libc::c_void, &mut info) };
    if found == 0 || info.dli_fname.is_null() {
        return Err(
            "no fmuResourceLocation was given and dladdr cannot tell where the FMU binary is"
                .into(),
        );
    }
    // SAFETY: dladdr returned a NUL-terminated path owned by the dynamic loader.
    let so = unsafe { std::ffi::CStr::from_ptr(info.dli_fname) };
    let so = PathBuf::from(so.to_string_lossy().into_owned());
    let dir = so
        .parent()
        .and_then(|p| p.parent())
        .and_then(|p| p.parent())
        .ok_or_else(|| {
            format!(
                "the FMU binary {} is not in binaries/<platform>/",
                so.display()
            )
        })?;
    Ok(dir.join("resources"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_of_the_forms_importers_pass() {
        for (uri, path) in [
            ("file:///tmp/x%20y/resources", "/tmp/x y/resources"),
            ("file://localhost/tmp/r", "/tmp/r"),
            ("file:/tmp/r/", "/tmp/r/"),
            ("/tmp/r", "/tmp/r"),
        ] {
            assert_eq!(from_uri(uri).unwrap(), PathBuf::from(path), "{uri}");
        }
        for bad in ["http://h/r", "file://host/r", "relative/r", "file:///a%2"] {
            assert!(from_uri(bad).is_err(), "{bad}");
        }
    }
}
