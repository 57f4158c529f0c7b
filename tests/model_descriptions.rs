//! The reviewed modelDescription files, FMI's structural rules and the GUIDs.

use robofmu::cosim::interface::Causality;
use robofmu::fmi2::description_files::{generation_date, reviewed};

#[test]
fn model_descriptions_are_current() {
    for e in robofmu::catalog() {
        if let Err(msg) = reviewed(e) {
            panic!("{msg}");
        }
    }
}

#[test]
fn every_interface_follows_fmi_rules() {
    for e in robofmu::catalog() {
        if let Err(errs) = e.interface.check_rules() {
            panic!("{}: {errs:#?}", e.interface.model_identifier);
        }
        assert!(e.guid.starts_with('{') && e.guid.len() == 38, "{}", e.guid);
        // Every input and output carries a unit or is dimensionless by declaration.
        for v in &e.interface.variables {
            if matches!(v.causality, Causality::Input | Causality::Output) {
                match &v.kind {
                    robofmu::cosim::interface::Kind::Real { unit, .. }
                        if v.name != "manipulability" =>
                    {
                        assert!(
                            unit.is_some(),
                            "{}: {} has no unit",
                            e.interface.model_identifier,
                            v.name
                        )
                    }
                    _ => {}
                }
                assert!(!v.description.is_empty(), "{} has no description", v.name);
            }
        }
    }
}

#[test]
fn guids_are_unique_and_generation_dates_have_the_fmi_form() {
    let mut seen = std::collections::HashSet::new();
    for e in robofmu::catalog() {
        assert!(seen.insert(e.guid), "duplicate GUID {}", e.guid);
        let xml = reviewed(e).unwrap();
        let d = generation_date(xml).expect("generationDateAndTime present");
        // YYYY-MM-DDThh:mm:ssZ
        let b = d.as_bytes();
        assert_eq!(b.len(), 20, "{d}");
        for (i, c) in b.iter().enumerate() {
            let ok = match i {
                4 | 7 => *c == b'-',
                10 => *c == b'T',
                13 | 16 => *c == b':',
                19 => *c == b'Z',
                _ => c.is_ascii_digit(),
            };
            assert!(ok, "{d} is not YYYY-MM-DDThh:mm:ssZ");
        }
    }
}
