//! Speed of the parallel robots: ns per forward-dynamics call (Gough–Stewart, Quattro) and
//! µs per 1 ms fmi2DoStep through the C ABI (the cdylib loaded with libloading, as an
//! importer would), with ZORO-1's forward dynamics (`arms::zoro1` + `SerialChain::aba`)
//! measured in the same run as the yardstick.
//!
//! `cargo bench --bench parallel_robots` (release profile). The C ABI part loads
//! `$ROBOFMU_LIB`, else `target/release/librobofmu.so` (build it first with
//! `cargo build --release --lib`); without it that part is skipped. Numbers are printed,
//! not asserted: wall-clock times depend on the machine.

use libloading::{Library, Symbol};
use nalgebra::{SVector, Vector3};
use robofmu::dynamics::arms::{zoro1, zoro1_default};
use robofmu::dynamics::gough_stewart::{home_pose, GoughStewart, GsWorkspace, Pose, Twist};
use robofmu::dynamics::quattro::{self, Quattro, QuattroParams};
use robofmu::dynamics::serial_chain::ChainData;
use robofmu::fmi2::types::*;
use std::ffi::{c_char, CString};
use std::hint::black_box;
use std::time::Instant;

/// Median over `rounds` of the mean time per call of `f` over `n` calls (ns).
fn time_ns(rounds: usize, n: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut per = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        let t0 = Instant::now();
        for k in 0..n {
            f(k);
        }
        per.push(t0.elapsed().as_nanos() as f64 / n as f64);
    }
    per.sort_by(f64::total_cmp);
    per[rounds / 2]
}

fn bench_dynamics() -> (f64, f64, f64, f64) {
    // ZORO-1: articulated-body forward dynamics at a generic configuration.
    let chain = zoro1(&zoro1_default()).expect("ZORO-1 defaults");
    let mut data = ChainData::<6>::new();
    let q = SVector::<f64, 6>::from([0.3, -0.4, 0.5, 0.2, -0.6, 0.1]);
    let qd = SVector::<f64, 6>::from([0.5, -0.2, 0.3, 0.8, -0.4, 0.6]);
    let tau = SVector::<f64, 6>::from([1.0, 2.0, -1.0, 0.3, 0.2, -0.1]);
    let zoro = time_ns(7, 200_000, |k| {
        let mut qk = q;
        qk[0] += 1e-9 * (k & 7) as f64;
        black_box(chain.aba(black_box(&qk), &qd, &tau, &mut data).unwrap());
    });

    // Gough–Stewart: checked forward dynamics (stroke + condition number, as the public
    // API does) and the integrator's unchecked path (what fmi2DoStep evaluates).
    let gs = GoughStewart::default();
    let mut ws = GsWorkspace::new();
    let pose = Pose::from_rpy(
        Vector3::new(0.02, -0.01, 0.62),
        Vector3::new(0.05, -0.03, 0.1),
    );
    let tw = Twist::new(Vector3::new(0.1, -0.05, 0.02), Vector3::new(0.2, 0.1, -0.3));
    let f = gs.static_forces(&mut ws, &home_pose()).unwrap();
    let gs_checked = time_ns(7, 100_000, |k| {
        let mut p = pose;
        p.position.x += 1e-9 * (k & 7) as f64;
        black_box(
            gs.forward_dynamics(&mut ws, black_box(&p), &tw, &f)
                .unwrap(),
        );
    });
    let gs_unchecked = time_ns(7, 100_000, |k| {
        let mut p = pose;
        p.position.x += 1e-9 * (k & 7) as f64;
        black_box(
            gs.forward_dynamics_unchecked(&mut ws, black_box(&p), &tw, &f)
                .unwrap(),
        );
    });

    // Quattro: forward dynamics (closed-form IK, Jacobian, Kane/Khalil assembly, Cholesky).
    let qm = Quattro::new(QuattroParams::default()).unwrap();
    let mut qws = qm.workspace();
    let home = qm.home_pose();
    let qp = quattro::Pose {
        t: home.t + Vector3::new(0.03, -0.02, 0.04),
        theta: 0.2,
    };
    let qtw = quattro::Twist {
        v: Vector3::new(0.1, 0.2, -0.1),
        wz: 0.5,
    };
    let qtau = qm.static_torques(&mut qws, &home).unwrap();
    let quattro_ns = time_ns(7, 200_000, |k| {
        let mut p = qp;
        p.t.x += 1e-9 * (k & 7) as f64;
        black_box(
            qm.forward_dynamics(&mut qws, black_box(&p), &qtw, &qtau)
                .unwrap(),
        );
    });
    (zoro, gs_checked, gs_unchecked, quattro_ns)
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type SetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
) -> fmi2Status;
type GetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

unsafe extern "C" fn quiet_logger(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _message: fmi2String,
) {
}

/// Actuator-space spring–damper the bench closes around a robot (constant forces hold a
/// parallel robot only at an unstable equilibrium): `u = hold − k (a − a0) − c ȧ` from the
/// outputs `pos`, `vel`.
struct Servo<'a> {
    pos: Vec<&'a str>,
    vel: Vec<&'a str>,
    k: f64,
    c: f64,
}

/// µs per 1 ms fmi2DoStep (with one fmi2GetReal and one fmi2SetReal per step) of FMU `id`
/// over `steps` steps; the inputs are `hold` plus a 2 Hz sine of amplitude `amp` (plus the
/// servo's feedback), so that the robot moves and the adaptive solver works.
fn bench_do_step(
    lib: &Library,
    id: &str,
    inputs: &[&str],
    hold: &[f64],
    amp: f64,
    servo: Option<&Servo>,
    steps: usize,
) -> Result<f64, String> {
    let entry = robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .ok_or(format!("{id} not in the catalog"))?;
    let vrs: Vec<fmi2ValueReference> = inputs
        .iter()
        .map(|n| {
            entry
                .interface
                .value_reference(n)
                .ok_or(format!("{id} has no {n}"))
        })
        .collect::<Result<_, _>>()?;
    let (pos_vr, vel_vr): (Vec<fmi2ValueReference>, Vec<fmi2ValueReference>) = match servo {
        Some(sv) => {
            let vr = |n: &&str| {
                entry
                    .interface
                    .value_reference(n)
                    .ok_or(format!("{id} has no {n}"))
            };
            (
                sv.pos.iter().map(vr).collect::<Result<_, _>>()?,
                sv.vel.iter().map(vr).collect::<Result<_, _>>()?,
            )
        }
        None => (Vec::new(), Vec::new()),
    };
    unsafe {
        let get_real: Symbol<GetReal> = lib.get(b"fmi2GetReal").map_err(|e| e.to_string())?;
        let instantiate: Symbol<Instantiate> =
            lib.get(b"fmi2Instantiate").map_err(|e| e.to_string())?;
        let setup: Symbol<Setup> = lib.get(b"fmi2SetupExperiment").map_err(|e| e.to_string())?;
        let enter: Symbol<Simple> = lib
            .get(b"fmi2EnterInitializationMode")
            .map_err(|e| e.to_string())?;
        let exit: Symbol<Simple> = lib
            .get(b"fmi2ExitInitializationMode")
            .map_err(|e| e.to_string())?;
        let set_real: Symbol<SetReal> = lib.get(b"fmi2SetReal").map_err(|e| e.to_string())?;
        let do_step: Symbol<DoStep> = lib.get(b"fmi2DoStep").map_err(|e| e.to_string())?;
        let free: Symbol<Free> = lib.get(b"fmi2FreeInstance").map_err(|e| e.to_string())?;
        // The logger is variadic in C; a non-variadic function with the fixed arguments is
        // what an importer's callback looks like at the ABI level on x86-64.
        let logger: fmi2CallbackLogger = Some(std::mem::transmute::<
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
            ),
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(quiet_logger));
        let cb = fmi2CallbackFunctions {
            logger,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let name = CString::new("bench").unwrap();
        let guid = CString::new(entry.guid).unwrap();
        // NULL resource location, as libcosim passes for FMUs without resources.
        let c = instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null::<c_char>(),
            &cb,
            0,
            0,
        );
        if c.is_null() {
            return Err(format!("{id}: fmi2Instantiate failed"));
        }
        let ok = |s: fmi2Status, what: &str| {
            if s == fmi2OK {
                Ok(())
            } else {
                Err(format!("{id}: {what} returned {s}"))
            }
        };
        ok(setup(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment")?;
        ok(enter(c), "fmi2EnterInitializationMode")?;
        ok(exit(c), "fmi2ExitInitializationMode")?;
        let h = 1e-3;
        let mut u = hold.to_vec();
        let n = pos_vr.len();
        let (mut a, mut ad, mut a0) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        if n > 0 {
            ok(
                get_real(c, pos_vr.as_ptr(), n, a0.as_mut_ptr()),
                "fmi2GetReal",
            )?;
        }
        let t0 = Instant::now();
        for k in 0..steps {
            let t = k as f64 * h;
            if let Some(sv) = servo {
                ok(
                    get_real(c, pos_vr.as_ptr(), n, a.as_mut_ptr()),
                    "fmi2GetReal",
                )?;
                ok(
                    get_real(c, vel_vr.as_ptr(), n, ad.as_mut_ptr()),
                    "fmi2GetReal",
                )?;
                for i in 0..n {
                    a[i] = -sv.k * (a[i] - a0[i]) - sv.c * ad[i];
                }
            }
            for (i, v) in u.iter_mut().enumerate() {
                *v = hold[i]
                    + amp * (2.0 * std::f64::consts::TAU * t + i as f64).sin()
                    + a.get(i).copied().unwrap_or(0.0);
            }
            ok(
                set_real(c, vrs.as_ptr(), vrs.len(), u.as_ptr()),
                "fmi2SetReal",
            )?;
            ok(do_step(c, t, h, 1), "fmi2DoStep")?;
        }
        let us = t0.elapsed().as_secs_f64() * 1e6 / steps as f64;
        free(c);
        Ok(us)
    }
}

fn names(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

fn main() {
    let (zoro, gs_checked, gs_unchecked, quattro_ns) = bench_dynamics();
    println!("forward dynamics, ns per call (median of 7 rounds):");
    println!("  ZORO-1 (zoro1 + SerialChain::aba)     {zoro:9.1} ns   1.00 x");
    println!(
        "  GoughStewart::forward_dynamics         {gs_checked:9.1} ns   {:.2} x ZORO-1 (with stroke and condition checks)",
        gs_checked / zoro
    );
    println!(
        "  GoughStewart::forward_dynamics_unchecked {gs_unchecked:7.1} ns   {:.2} x ZORO-1 (the path fmi2DoStep integrates)",
        gs_unchecked / zoro
    );
    println!(
        "  Quattro::forward_dynamics              {quattro_ns:9.1} ns   {:.2} x ZORO-1",
        quattro_ns / zoro
    );

    let path =
        std::env::var("ROBOFMU_LIB").unwrap_or_else(|_| "target/release/librobofmu.so".into());
    let lib = match unsafe { Library::new(&path) } {
        Ok(l) => l,
        Err(e) => {
            println!("C ABI: skipped, cannot load {path}: {e} (cargo build --release --lib)");
            return;
        }
    };
    let gs = GoughStewart::default();
    let hold_gs = gs
        .static_forces(&mut GsWorkspace::new(), &home_pose())
        .unwrap();
    let qm = Quattro::new(QuattroParams::default()).unwrap();
    let hold_q = qm
        .static_torques(&mut qm.workspace(), &qm.home_pose())
        .unwrap();
    let f: Vec<String> = (1..=6).map(|i| format!("f[{i}]")).collect();
    let tau: Vec<String> = (1..=4).map(|i| format!("tau[{i}]")).collect();
    let zoro_tau: Vec<String> = (1..=6).map(|i| format!("tau[{i}]")).collect();
    let leg_q: Vec<String> = (1..=6).map(|i| format!("leg[{i}].q")).collect();
    let leg_qd: Vec<String> = (1..=6).map(|i| format!("leg[{i}].qd")).collect();
    let q4: Vec<String> = (1..=4).map(|i| format!("q[{i}]")).collect();
    let qd4: Vec<String> = (1..=4).map(|i| format!("qd[{i}]")).collect();
    let gs_servo = Servo {
        pos: names(&leg_q),
        vel: names(&leg_qd),
        k: 3000.0,
        c: 300.0,
    };
    let q_servo = Servo {
        pos: names(&q4),
        vel: names(&qd4),
        k: 50.0,
        c: 5.0,
    };
    println!("C ABI ({path}), µs per 1 ms fmi2DoStep (+ fmi2GetReal, fmi2SetReal), dopri45 at the default tolerance 1e-6, 2000 steps:");
    for (id, inputs, hold, amp, servo) in [
        (
            "GoughStewart",
            names(&f),
            hold_gs.to_vec(),
            20.0,
            Some(&gs_servo),
        ),
        ("Quattro", names(&tau), hold_q.to_vec(), 0.5, Some(&q_servo)),
        ("Zoro1", names(&zoro_tau), vec![0.0; 6], 0.2, None),
    ] {
        match bench_do_step(&lib, id, &inputs, &hold, amp, servo, 2000) {
            Ok(us) => println!("  {id:<14} {us:8.2} µs"),
            Err(e) => println!("  {id:<14} failed: {e}"),
        }
    }
}
