//! The reviewed `modelDescription/<Id>.xml` files against what the code generates.

use super::catalog::FmuEntry;
use super::checked_in;
use super::model_description::{date_time, render};

const DATE_ATTR: &str = "generationDateAndTime=\"";

/// The value of `generationDateAndTime` in an XML text.
pub fn generation_date(xml: &str) -> Option<&str> {
    let start = xml.find(DATE_ATTR)? + DATE_ATTR.len();
    let len = xml[start..].find('"')?;
    Some(&xml[start..start + len])
}

fn without_date(xml: &str) -> String {
    match generation_date(xml) {
        Some(d) => xml.replacen(&format!("{DATE_ATTR}{d}\""), DATE_ATTR, 1),
        None => xml.to_string(),
    }
}

/// The description the code generates for `e`, dated `date`.
pub fn generated(e: &FmuEntry, date: &str) -> Result<String, String> {
    render(e.interface, e.guid, date)
}

/// The reviewed XML of `e`, if it equals the generated one except for its date.
pub fn reviewed(e: &FmuEntry) -> Result<&'static str, String> {
    let id = &e.interface.model_identifier;
    let file = checked_in::find(id).ok_or_else(|| {
        format!(
            "modelDescription/{id}.xml does not exist: run `cargo run --bin packaging -- regen`"
        )
    })?;
    let fresh = generated(e, "")?;
    if without_date(file) != without_date(&fresh) {
        return Err(format!(
            "modelDescription/{id}.xml is stale: the Rust interface changed; run \
             `cargo run --bin packaging -- regen` and review the diff"
        ));
    }
    Ok(file)
}

/// The text to write to `modelDescription/<Id>.xml`: the old file when nothing but the
/// date would change, else the new one dated now.
pub fn regenerated(e: &FmuEntry, old: Option<&str>) -> Result<String, String> {
    let fresh = generated(e, "")?;
    if let Some(old) = old {
        if without_date(old) == without_date(&fresh) {
            return Ok(old.to_string());
        }
    }
    generated(e, &date_time(std::time::SystemTime::now()))
}
