//! Steps a flexible mobile manipulator FMU's unit with a fixed-cost solver through the open-loop
//! torque program of `benches/real_time.rs` (`tests/common/flex_open_loop.rs`: every mode
//! rings, the arm whips):
//! the driver of `packaging/callgrind-step-cost.sh`, which runs it under valgrind
//! --tool=callgrind and dumps the instructions of every call of `one_step`, one 1 ms
//! `do_step`, to show that the fixed-cost step executes the same work whatever the state.
//!
//! ```text
//! cargo build --profile fmu-dev --example step_cost
//! target/fmu-dev/examples/step_cost MODEL METHOD FIXED_STEP STEPS
//! ```
//! e.g. `step_cost MobileFlex3 5 5e-4 10000` (rosw4 at 0.5 ms substeps).

#[path = "../tests/common/flex_open_loop.rs"]
mod flex_open_loop;

use robofmu::cosim::{StepOutcome, Unit};
use std::hint::black_box;

const H: f64 = 1e-3;

/// One communication step: the function whose calls callgrind dumps.
#[inline(never)]
fn one_step(u: &mut dyn Unit, t: f64) -> StepOutcome {
    u.do_step(t, H)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: step_cost MODEL METHOD FIXED_STEP STEPS";
    let [model, method, fixed_step, steps] = args.as_slice() else {
        panic!("{usage}");
    };
    let method: i64 = method.parse().expect(usage);
    let fixed_step: f64 = fixed_step.parse().expect(usage);
    let steps: usize = steps.parse().expect(usage);
    let e = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == model.as_str())
        .unwrap_or_else(|| panic!("no model {model} in the catalog"));
    let vr = |n: &str| {
        e.interface
            .value_reference(n)
            .unwrap_or_else(|| panic!("{model}: no {n}")) as usize
    };
    let mut u = e.instantiate();
    u.setup_experiment(None, 0.0, None);
    u.set_real(vr("solver.fixed_step"), fixed_step).unwrap();
    for (name, v) in flex_open_loop::START {
        u.set_real(vr(name), v).unwrap();
    }
    u.set_integer(vr("solver.method"), method).unwrap();
    u.exit_initialization().unwrap();
    for (name, v) in flex_open_loop::TORQUES {
        u.set_real(vr(name), v).unwrap();
    }
    let z = vr("ee.p[3]");
    for k in 0..steps {
        let t = k as f64 * H;
        if let StepOutcome::Discard { reason, .. } = one_step(&mut *u, t) {
            panic!("Discard at t = {t}: {reason}");
        }
        black_box(u.get_real(z).unwrap());
    }
    println!(
        "ee.p[3] = {:.9} m at t = {} s",
        u.get_real(z).unwrap(),
        steps as f64 * H
    );
}
