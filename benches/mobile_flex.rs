//! Speed of the mobile-manipulator FMUs (Korayem & Shafei): µs per evaluation of the equations of
//! motion (x' = f(x, u), the dynamics alone) and µs per 1 ms communication step of the FMU
//! unit (solver + model, in process: the C ABI adds a few hundred ns, see `fmu_step`), with
//! the explicit (dopri45) and the implicit (sdirk4) solver, and the real-time factor
//! 1 ms / (time per step).
//!
//! `cargo bench --profile fmu-dev --bench mobile_flex`. Prints a table (both solvers per row, in the
//! same run, and their ratio); asserts nothing about time. First, the cost of one exact
//! directional derivative (`fmi2GetDirectionalDerivative`, one Jacobian column of f and g in
//! dual numbers) against one evaluation of f and of f and g, through the FMU's model;
//! `ROBOFMU_BENCH=directional` stops there.

use robofmu::dynamics::flexible::{MobileManipulator, MobileManipulatorParams};
use robofmu::models::mobile_flex::FlexConfig;
use robofmu::models::mobile_flex_entry;
use std::hint::black_box;
use std::time::Instant;

fn evaluation_us(name: &str, p: MobileManipulatorParams) {
    let mm = MobileManipulator::new(p).unwrap();
    let mut ws = mm.workspace();
    let l = mm.layout();
    let n = mm.links().len();
    let x: Vec<f64> = (0..l.len).map(|i| 0.01 * ((i * 7) % 11) as f64).collect();
    let mut dx = vec![0.0; l.len];
    let tau = vec![0.1; n];
    let reps = 20_000;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..reps {
            mm.derivatives(&mut ws, black_box(&x), &tau, 0.2, 0.1, &mut dx)
                .unwrap();
            black_box(&dx);
        }
        best = best.min(t.elapsed().as_secs_f64() / reps as f64);
    }
    // Stiffness: the largest |eigenvalue| of ∂f/∂x (forward differences) at this state,
    // which bounds the explicit solver's stable step (DOPRI5: h·|λ| ≲ 3.3).
    let n_x = l.len;
    let mut jac = nalgebra::DMatrix::zeros(n_x, n_x);
    let mut xp = x.clone();
    let mut dxp = vec![0.0; n_x];
    mm.derivatives(&mut ws, &x, &tau, 0.2, 0.1, &mut dx)
        .unwrap();
    for j in 0..n_x {
        let d = 1e-7 * x[j].abs().max(1e-3);
        xp[j] = x[j] + d;
        mm.derivatives(&mut ws, &xp, &tau, 0.2, 0.1, &mut dxp)
            .unwrap();
        for i in 0..n_x {
            jac[(i, j)] = (dxp[i] - dx[i]) / d;
        }
        xp[j] = x[j];
    }
    let lmax = jac
        .complex_eigenvalues()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    println!(
        "{name:<12} {} states: one evaluation of f(x, u) {:8.2} µs; max |eig(df/dx)| = {:.3e} 1/s \
         ({:.0} Hz), explicit stable step <= {:.2e} s",
        l.len,
        best * 1e6,
        lmax,
        lmax / (2.0 * std::f64::consts::PI),
        3.3 / lmax
    );
}

/// Seconds per 1 ms communication step; `kv` overrides every link's Kelvin–Voigt K_v.
fn step_seconds(id: &str, method: i64, tol: f64, kv: Option<f64>, steps: usize) -> f64 {
    let e = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .expect("model in catalog");
    let vr = |n: &str| e.interface.value_reference(n).unwrap() as usize;
    let mut u = e.instantiate();
    u.setup_experiment(Some(tol), 0.0, None);
    u.set_integer(vr("solver.method"), method).unwrap();
    if let Some(kv) = kv {
        for i in 1.. {
            match e.interface.value_reference(&format!("link[{i}].kv")) {
                Some(r) => u.set_real(r as usize, kv).unwrap(),
                None => break,
            }
        }
    }
    u.set_real(vr("qd0[1]"), 0.5).unwrap();
    u.set_real(vr("q0[2]"), 0.3).unwrap();
    u.exit_initialization().unwrap();
    u.set_real(vr("tau[1]"), 0.2).unwrap();
    u.set_real(vr("tau[2]"), 1.5).unwrap();
    u.set_real(vr("tauR"), 0.3).unwrap();
    u.set_real(vr("tauL"), 0.2).unwrap();
    let h = 1e-3;
    // Warm-up (first step sizes, Jacobian).
    let mut t = 0.0;
    for _ in 0..20 {
        assert_eq!(u.do_step(t, h), robofmu::cosim::StepOutcome::Ok);
        t += h;
    }
    let start = Instant::now();
    for _ in 0..steps {
        assert_eq!(u.do_step(t, h), robofmu::cosim::StepOutcome::Ok);
        black_box(u.get_real(vr("ee.p[3]")).unwrap());
        t += h;
    }
    start.elapsed().as_secs_f64() / steps as f64
}

/// Both solvers on the same motion, in the same run, and their ratio.
fn solver_pair(id: &str, tol: f64, kv: Option<f64>, steps: usize) {
    let h = 1e-3;
    let explicit = step_seconds(id, 1, tol, kv, steps);
    let implicit = step_seconds(id, 3, tol, kv, steps);
    let kv = kv.map_or("default".to_string(), |k| format!("{k:.0e}"));
    for (name, per) in [("dopri45", explicit), ("sdirk4", implicit)] {
        println!(
            "{id:<12} K_v {kv:<7} {name:<8} 1 ms step (rel tol {tol:.0e}, get ee.p[3]): {:9.1} µs   real-time factor {:7.2}",
            per * 1e6,
            h / per
        );
    }
    println!(
        "{id:<12} K_v {kv:<7} sdirk4 / dopri45 time per step: {:.2}",
        implicit / explicit
    );
}

/// µs per `derivatives`, per `derivatives` + `outputs` and per directional derivative (one
/// column: f and g along one seeded state) of the FMU's model at a moving state, best of 5.
fn directional_us(name: &str, cfg: FlexConfig, quasi_static: bool) {
    let e = mobile_flex_entry(name, cfg);
    let iface = e.interface;
    let mut unit = e.instantiate();
    let qs = iface
        .value_reference("model.quasi_static_axial_torsion")
        .unwrap();
    unit.set_boolean(qs as usize, quasi_static).unwrap();
    unit.exit_initialization().unwrap();
    let (nx, ny) = (iface.n_states, iface.n_outputs);
    let mut x = vec![0.0; nx];
    unit.continuous_states(&mut x).unwrap();
    for (i, v) in x.iter_mut().enumerate() {
        *v += 1e-3 * ((i * 7) % 11) as f64;
    }
    unit.set_continuous_states(&x).unwrap();
    for (k, (vr, _)) in iface.inputs().enumerate() {
        unit.set_real(vr, 0.1 * (k + 1) as f64).unwrap();
    }
    let (mut dx, mut y) = (vec![0.0; nx], vec![0.0; ny]);
    let (mut ddx, mut dy) = (vec![0.0; nx], vec![0.0; ny]);
    let outputs: Vec<usize> = iface.outputs().map(|(vr, _)| vr).collect();
    let reps = 2000;
    let time = |f: &mut dyn FnMut()| {
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            best = best.min(t.elapsed().as_secs_f64() / reps as f64);
        }
        best * 1e6
    };
    let f = time(&mut || {
        unit.state_derivatives(&mut dx).unwrap();
        black_box(&dx);
    });
    let fg = time(&mut || {
        // A state change makes the outputs be evaluated again.
        unit.set_continuous_states(black_box(&x)).unwrap();
        unit.state_derivatives(&mut dx).unwrap();
        for (o, &vr) in y.iter_mut().zip(&outputs) {
            *o = unit.get_real(vr).unwrap();
        }
        black_box(&y);
    });
    let mut sx = vec![0.0; nx];
    sx[0] = 1.0;
    let su = vec![0.0; iface.n_inputs];
    let dd = time(&mut || {
        unit.directional_derivative(black_box(&sx), &su, &mut ddx, &mut dy)
            .unwrap();
        black_box(&ddx);
    });
    println!(
        "{name:<16} {nx} states, {ny} outputs: f {f:7.2} µs, f and g {fg:7.2} µs, one directional \
         derivative of f and g {dd:7.2} µs ({:.1}× f, {:.1}× f and g)",
        dd / f,
        dd / fg
    );
}

fn main() {
    directional_us("MobileFlex2", FlexConfig::mobile_flex2(), false);
    directional_us("MobileFlex3", FlexConfig::mobile_flex3(), false);
    directional_us("MobileFlex3 qs", FlexConfig::mobile_flex3(), true);
    if std::env::var("ROBOFMU_BENCH").as_deref() == Ok("directional") {
        return;
    }
    evaluation_us("MobileFlex2", MobileManipulatorParams::mobile_flex2());
    evaluation_us("MobileFlex3", MobileManipulatorParams::mobile_flex3());
    for (id, steps) in [("MobileFlex2", 2000), ("MobileFlex3", 200)] {
        for tol in [1e-6, 1e-4] {
            solver_pair(id, tol, None, steps);
        }
    }
    // Structural damping that overdamps the fast axial/torsional modes (Kelvin–Voigt
    // retardation time K_v/E = 1e-4 s and 1e-3 s: damping ratio of the first bending mode
    // 2.4 % and 24 %): the system becomes stiff, the explicit method is held at its
    // stability limit and the implicit one takes the steps the slow motion allows.
    for kv in [7e6, 7e7] {
        for tol in [1e-6, 1e-4] {
            solver_pair("MobileFlex3", tol, Some(kv), 100);
        }
    }
}
