//! Evaluates the f64 equations of motion of Korayem & Shafei K times for the paper's case (n links with
//! m bending modes each, mobile base): the driver of the machine-independent count
//! `packaging/callgrind-op-count.sh`, which runs it under valgrind --tool=callgrind for two K
//! and differences the instruction counts, so that building the model (mode shapes, mode
//! integrals) cancels.
//!
//! ```text
//! cargo build --profile fmu-dev --example eom_eval
//! target/fmu-dev/examples/eom_eval N M K forward|inertia
//! ```
//! `forward`: the forward dynamics I(Θ) u̇ = Re solved for u̇ (`quasi_accelerations`, eqs.
//! 54–56, 90–102, Cholesky included), what the FMU evaluates; `inertia`: I(Θ) alone
//! (`inertia_matrix`).

use robofmu::dynamics::flexible::op_count::{generic_state, paper_case};
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize| -> usize {
        args.get(i)
            .and_then(|a| a.parse().ok())
            .unwrap_or_else(|| panic!("usage: eom_eval N M K forward|inertia"))
    };
    let (n, m, k) = (num(0), num(1), num(2));
    let what = args.get(3).map(String::as_str).unwrap_or("forward");
    let model = paper_case(n, m).expect("valid model");
    let mut ws = model.workspace();
    let l = model.layout();
    // The state of the operation count: generic, no zeros or ones.
    let (theta, u, _) = generic_state(&model);
    let tau: Vec<f64> = (0..n).map(|i| 0.2 + 0.1 * i as f64).collect();
    let mut udot = vec![0.0; l.quasi];
    let mut check = 0.0;
    for _ in 0..k {
        match what {
            "forward" => {
                model
                    .quasi_accelerations(
                        &mut ws,
                        black_box(&theta),
                        black_box(&u),
                        &tau,
                        0.3,
                        0.1,
                        &mut udot,
                    )
                    .expect("forward dynamics");
                check += black_box(&udot)[0];
            }
            "inertia" => {
                let i = model
                    .inertia_matrix(&mut ws, black_box(&theta))
                    .expect("inertia");
                check += black_box(i)[(0, 0)];
            }
            other => panic!("unknown evaluation {other:?}: forward or inertia"),
        }
    }
    // Not printed: formatting a different number at each K would not cancel.
    black_box(check);
}
