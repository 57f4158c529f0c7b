//! Memory check driver: cycles of instantiate → initialise → step → get, serialise,
//! deserialise, set and free the FMU state → free, for every catalog FMU, through the shipped
//! binary loaded as an importer loads it. Meant to run under valgrind:
//!
//! ```text
//! cargo build --profile fmu-dev --example abuse_cycles
//! valgrind --tool=memcheck --leak-check=full --error-exitcode=1 \
//!     target/fmu-dev/examples/abuse_cycles [cycles]
//! ```
//! ROBOFMU_LIB selects the binary (default: librobofmu.so of the same profile).

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1000);
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in robofmu::catalog() {
        for k in 0..cycles {
            let s = Session::initialised(&api, e, k, Some(1e-6), &[], &[]);
            let u = s.input_vrs();
            // Near the start values, which keep every FMU in its domain (controllers start at
            // the robot's home signals).
            let vals: Vec<f64> = e
                .interface
                .start_values()
                .inputs
                .iter()
                .map(|v| v + 1e-4)
                .collect();
            assert_eq!(s.set_real(&u, &vals), OK);
            for n in 0..5 {
                assert_eq!(s.do_step(n as f64 * 1e-3, 1e-3), OK);
            }
            let st = s.get_state();
            let bytes = s.serialize(st);
            let (status, copy) = s.deserialize(&bytes);
            assert_eq!(status, OK);
            assert_eq!(s.set_state(copy), OK);
            // A refused state must not leak either.
            let (status, none) = s.deserialize(&bytes[..bytes.len() / 2]);
            assert_eq!(status, ERROR);
            assert!(none.is_null());
            s.free_state(copy);
            s.free_state(st);
            s.log();
            drop(s);
        }
        println!("{}: {cycles} cycles", e.interface.model_identifier);
    }
}
