//! The flexible mobile manipulator (Korayem & Shafei) in real time: for MobileFlex2,
//! MobileFlex3 and generated (4, 2) and (6, 3) configurations, every solver option on the
//! same motion in one run: median and worst µs per 1 ms communication step (each step timed
//! on its own), the real-time factor 1 ms / median, the right-hand-side evaluations per step,
//! and the accuracy against a tight-tolerance reference (dopri45 at rel 1e-10, abs 1e-13):
//! the largest deviation of the end-effector position (m) and of the joint angles (rad) at
//! the 1 ms points. Steps timed: 10,000 for the fast rows, fewer for the slow ones (the
//! `steps` column); the accuracy is over the reference's horizon (`over s`: 3 s for
//! MobileFlex2, 1 s for MobileFlex3, 0.3 and 0.1 s for the generated ones, whose references
//! cost up to 0.1 s per step) or the run, whichever is shorter. The reference's own uncertainty (against rel 1e-9, abs 1e-12) is printed
//! with it.
//!
//! The motion is the open-loop torque program of `tests/common/flex_open_loop.rs` (the one of
//! `benches/mobile_flex.rs`), at default parameters: its torque steps on an arm out of
//! equilibrium excite every mode.
//!
//! `MobileFlex2pid` and `MobileFlex3pid` are the PID systems' motion instead: the shipped
//! MobileFlex2_PID and MobileFlex3_PID systems (their design from `packaging/systems.rs`:
//! QuinticTrajectory3 → PID3 → robot, the arm starting at rest in its static deflection, 3 s)
//! closed in process at 1 ms, Gauss–Seidel (the controller reads the robot at t, its torque
//! drives the robot over [t, t + 1 ms]: stable at 1 ms, where a Jacobi master needs 0.1 ms
//! for MobileFlex2), the reference the same loop with the robot at dopri45 rel 1e-10. Only
//! the robot's step is timed. `MobileFlex3pidqs` is the same with the quasi-static axial and
//! torsional modes.
//!
//! Each step is timed twice: wall clock, and the CPU time of this thread
//! (CLOCK_THREAD_CPUTIME_ID), which leaves out the time the scheduler gave to other processes
//! on a shared machine (`cpu worst`). The CPU clock is a system call: its window encloses the
//! wall one and includes about one such call (0.5 µs on the 2-core machine), the wall window
//! none.
//!
//! The fixed-cost rows (rosw, rosw4) run in `PASSES` identical passes, and `own med` and
//! `own worst` are the median and worst over the steps of each step's least wall time over
//! the passes: the step's own cost, which the machine's slow spells (on the shared virtual
//! machine, everything up to about 1.5× slower for hundreds of µs to seconds, in the CPU clock
//! too) are unlikely to reach in every pass. The other columns are the first pass's. Their
//! PID rows are timed over 10,000 steps, the arm holding its target after the motion's 3 s.
//!
//! The `qs` cases set `model.quasi_static_axial_torsion`: their reference is the quasi-static
//! model's own, and a line before their rows gives that reference's deviation from the
//! dynamic model's (the option's model error).
//!
//! `cargo bench --profile fmu-dev --bench real_time` (in process: the C ABI adds a few hundred
//! ns per step, see `fmu_step`); `ROBOFMU_RT_CASE=MobileFlex3` runs one configuration
//! (MobileFlex2, MobileFlex2pid, MobileFlex3, MobileFlex3pid, MobileFlex3pidqs, MobileFlex3qs,
//! (4,2), (4,2)qs, (6,3), (6,3)qs), and `ROBOFMU_RT_SOLVER=rosw4` only the solvers whose
//! label starts so (the reference is always run).
//! Asserts nothing about time.

#[path = "../tests/common/flex_open_loop.rs"]
mod flex_open_loop;
#[path = "../packaging/systems.rs"]
#[allow(dead_code)] // the bench uses the flexible systems' design, not the SSP writer
mod systems;

use robofmu::cosim::{StepOutcome, Unit};
use robofmu::fmi2::catalog::FmuEntry;
use robofmu::models::mobile_flex::FlexConfig;
use std::hint::black_box;
use std::time::Instant;

const H: f64 = 1e-3;

/// A solver option: `solver.method`, the tolerance (adaptive ones), `solver.fixed_step`.
struct Solver {
    name: &'static str,
    method: i64,
    rel_tol: f64,
    abs_tol: f64,
    fixed_step: f64,
}

const fn adaptive(name: &'static str, method: i64, rel_tol: f64, abs_tol: f64) -> Solver {
    Solver {
        name,
        method,
        rel_tol,
        abs_tol,
        fixed_step: 1e-4,
    }
}

const fn fixed(name: &'static str, method: i64, fixed_step: f64) -> Solver {
    Solver {
        name,
        method,
        rel_tol: 1e-6,
        abs_tol: 1e-9,
        fixed_step,
    }
}

/// CPU time of the calling thread (s).
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: a valid pointer to a timespec; the clock id is a constant Linux provides.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// One recorded run: wall and CPU seconds per step and (ee.p, q) after every step.
struct Run {
    seconds: Vec<f64>,
    cpu_seconds: Vec<f64>,
    /// Per step, the least wall time of `PASSES` identical passes (fixed-cost rows; else
    /// empty): the step's own cost, without the machine's slow spells.
    own_seconds: Vec<f64>,
    ee: Vec<[f64; 3]>,
    q: Vec<Vec<f64>>,
    evaluations: Option<usize>,
    failure: Option<String>,
}

/// What drives the robot: the open-loop torque program, or a joint-PID system closed around
/// it at the 1 ms step.
#[derive(Clone, Copy)]
enum Motion {
    OpenLoop,
    Pid(&'static systems::System),
}

/// Component `name` of `sys`.
fn component<'s>(sys: &'s systems::System, name: &str) -> &'s systems::Component {
    sys.components
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("{}: no component {name}", sys.name))
}

/// A unit of component `c`'s FMU, set up with its parameters and initialised.
fn initialised(c: &systems::Component) -> Box<dyn Unit> {
    let e = shipped(c.fmu);
    let mut u = e.instantiate();
    u.setup_experiment(None, 0.0, None);
    set_parameters(&mut *u, e, c);
    u.exit_initialization().unwrap();
    u
}

/// Component `c`'s parameters into `u`, a unit of `e`.
fn set_parameters(u: &mut dyn Unit, e: &FmuEntry, c: &systems::Component) {
    for (name, v) in &c.parameters {
        u.set_real(vr_of(e, name), *v).unwrap();
    }
    for (name, v) in &c.booleans {
        u.set_boolean(vr_of(e, name), *v).unwrap();
    }
}

fn vr_of(e: &FmuEntry, n: &str) -> usize {
    e.interface
        .value_reference(n)
        .unwrap_or_else(|| panic!("{}: no {n}", e.interface.model_identifier)) as usize
}

/// The trajectory and PID of a `Motion::Pid` system, stepped Gauss–Seidel with the robot:
/// the controller reads the robot's outputs at t, its torque drives the robot over [t, t + h].
struct PidLoop {
    trajectory: Box<dyn Unit>,
    controller: Box<dyn Unit>,
    /// (trajectory or robot output, controller input) per connection into the controller.
    into_controller: Vec<(bool, usize, usize)>,
    /// (controller output, robot input).
    into_robot: Vec<(usize, usize)>,
}

impl PidLoop {
    fn new(sys: &systems::System, robot: &FmuEntry) -> Self {
        let (trajectory, controller) = (component(sys, "trajectory"), component(sys, "controller"));
        let (trajectory_fmu, controller_fmu) = (shipped(trajectory.fmu), shipped(controller.fmu));
        let mut into_controller = Vec::new();
        let mut into_robot = Vec::new();
        for (from, var, to, var2) in &sys.connections {
            match (*from, *to) {
                ("trajectory", "controller") => into_controller.push((
                    true,
                    vr_of(trajectory_fmu, var),
                    vr_of(controller_fmu, var2),
                )),
                ("robot", "controller") => {
                    into_controller.push((false, vr_of(robot, var), vr_of(controller_fmu, var2)))
                }
                ("controller", "robot") => {
                    into_robot.push((vr_of(controller_fmu, var), vr_of(robot, var2)))
                }
                other => panic!("unexpected connection {other:?}"),
            }
        }
        PidLoop {
            trajectory: initialised(trajectory),
            controller: initialised(controller),
            into_controller,
            into_robot,
        }
    }

    /// The controller's torques at t into the robot's inputs.
    fn close(&mut self, robot: &mut dyn Unit) {
        for &(from_trajectory, out, inp) in &self.into_controller {
            let v = if from_trajectory {
                self.trajectory.get_real(out).unwrap()
            } else {
                robot.get_real(out).unwrap()
            };
            self.controller.set_real(inp, v).unwrap();
        }
        for &(out, inp) in &self.into_robot {
            let tau = self.controller.get_real(out).unwrap();
            robot.set_real(inp, tau).unwrap();
        }
    }

    fn step(&mut self, t: f64) {
        for u in [&mut self.trajectory, &mut self.controller] {
            assert!(
                matches!(u.do_step(t, H), StepOutcome::Ok),
                "controller step"
            );
        }
    }
}

/// Identical passes of a fixed-cost row (below).
const PASSES: usize = 7;

/// `run_pass`; for the fixed-cost methods `PASSES` times, each step's least time kept in
/// `own_seconds`. The passes are the same computation (checked: the same outputs to the bit),
/// seconds apart, so a slow spell of the machine (see the top of the file) is unlikely to hit
/// the same step in every pass: the worst of the least times is the worst of the steps' own
/// costs.
fn run(e: &FmuEntry, s: &Solver, quasi_static: bool, motion: Motion, steps: usize) -> Run {
    let mut r = run_pass(e, s, quasi_static, motion, steps);
    if r.evaluations.is_some() {
        r.own_seconds = r.seconds.clone();
        for _ in 1..PASSES {
            let again = run_pass(e, s, quasi_static, motion, steps);
            assert!(
                again.ee == r.ee && again.q == r.q,
                "{}: the passes differ",
                s.name
            );
            for (own, t) in r.own_seconds.iter_mut().zip(&again.seconds) {
                *own = own.min(*t);
            }
        }
    }
    r
}

/// One run of `steps` communication steps, each timed on its own.
fn run_pass(e: &FmuEntry, s: &Solver, quasi_static: bool, motion: Motion, steps: usize) -> Run {
    let vr = |n: &str| vr_of(e, n);
    let joints = (1..)
        .take_while(|i| e.interface.value_reference(&format!("q[{i}]")).is_some())
        .count();
    let mut u: Box<dyn Unit> = e.instantiate();
    u.setup_experiment(Some(s.rel_tol), 0.0, None);
    for (name, v) in [
        ("solver.abs_tol", s.abs_tol),
        ("solver.fixed_step", s.fixed_step),
    ] {
        u.set_real(vr(name), v).unwrap();
    }
    match motion {
        Motion::OpenLoop => {
            for (name, v) in flex_open_loop::START {
                u.set_real(vr(name), v).unwrap();
            }
        }
        Motion::Pid(sys) => set_parameters(&mut *u, e, component(sys, "robot")),
    }
    u.set_integer(vr("solver.method"), s.method).unwrap();
    u.set_integer(vr("solver.max_steps"), 100_000_000).unwrap();
    u.set_boolean(vr("model.quasi_static_axial_torsion"), quasi_static)
        .unwrap();
    u.exit_initialization().unwrap();
    let mut pid = match motion {
        Motion::OpenLoop => {
            for (name, v) in flex_open_loop::TORQUES {
                u.set_real(vr(name), v).unwrap();
            }
            None
        }
        Motion::Pid(sys) => Some(PidLoop::new(sys, e)),
    };
    let ee_vr: Vec<usize> = (1..=3).map(|k| vr(&format!("ee.p[{k}]"))).collect();
    let q_vr: Vec<usize> = (1..=joints).map(|k| vr(&format!("q[{k}]"))).collect();
    let mut r = Run {
        seconds: Vec::with_capacity(steps),
        cpu_seconds: Vec::with_capacity(steps),
        own_seconds: Vec::new(),
        ee: Vec::with_capacity(steps),
        q: Vec::with_capacity(steps),
        evaluations: None,
        failure: None,
    };
    for k in 0..steps {
        let t = k as f64 * H;
        if let Some(p) = pid.as_mut() {
            p.close(u.as_mut());
        }
        // Only the robot's step is timed. The thread's CPU clock is a system call (about
        // 0.5 µs here, against 30 ns for the wall clock): it is read outside the wall window.
        let cpu_start = thread_cpu_seconds();
        let start = Instant::now();
        let outcome = u.do_step(t, H);
        let z = u.get_real(ee_vr[2]).unwrap();
        r.seconds.push(start.elapsed().as_secs_f64());
        r.cpu_seconds.push(thread_cpu_seconds() - cpu_start);
        if let Some(p) = pid.as_mut() {
            p.step(t);
        }
        black_box(z);
        if let StepOutcome::Discard { reason, .. } = outcome {
            r.failure = Some(format!("Discard at t = {t}: {reason}"));
            break;
        }
        r.ee.push(std::array::from_fn(|i| u.get_real(ee_vr[i]).unwrap()));
        r.q.push(q_vr.iter().map(|&v| u.get_real(v).unwrap()).collect());
    }
    // The fixed-cost methods' evaluations per step (counted in tests/real_time.rs): rosw
    // differences the joint angles' columns, rosw4 one column of its lagged correction.
    use robofmu::cosim::rosenbrock::RosenbrockW;
    let substeps = RosenbrockW::substeps(H, s.fixed_step) as usize;
    r.evaluations = match s.method {
        4 => Some(RosenbrockW::new(1).evaluations_per_call(joints, substeps)),
        5 => Some(
            RosenbrockW::accurate(1).evaluations_per_call(RosenbrockW::LAGGED_PER_CALL, substeps),
        ),
        _ => None,
    };
    r
}

/// Largest deviation (ee position in m, joint angles in rad) of `a` from `b` over their
/// common steps.
fn deviation(a: &Run, b: &Run) -> (f64, f64) {
    let mut ee: f64 = 0.0;
    let mut q: f64 = 0.0;
    for k in 0..a.ee.len().min(b.ee.len()) {
        for i in 0..3 {
            ee = ee.max((a.ee[k][i] - b.ee[k][i]).abs());
        }
        for (x, y) in a.q[k].iter().zip(&b.q[k]) {
            q = q.max((x - y).abs());
        }
    }
    (ee, q)
}

/// Median, 99.9th percentile and worst of the step times.
fn percentiles(v: &[f64]) -> (f64, f64, f64) {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    (s[s.len() / 2], s[s.len() * 999 / 1000], s[s.len() - 1])
}

/// A configuration, the steps of its reference (the accuracy horizon) and, per solver, the
/// steps timed (fewer for the slow ones).
struct Case {
    label: String,
    entry: &'static FmuEntry,
    /// `model.quasi_static_axial_torsion` (the reference too: its own model).
    quasi_static: bool,
    motion: Motion,
    reference_steps: usize,
    solvers: Vec<(Solver, usize)>,
}

fn shipped(id: &str) -> &'static FmuEntry {
    robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .expect("model in catalog")
}

fn generated(links: usize, modes: usize) -> &'static FmuEntry {
    let list = |m: usize| vec![m.to_string(); links].join(",");
    let spec = format!(
        "by={};bz={};ax={};tor={}",
        list(modes),
        list(modes),
        list(1),
        list(1)
    );
    let cfg = FlexConfig::parse(&spec).expect("spec");
    let id = format!("MobileFlex_{links}x{modes}");
    Box::leak(Box::new(FmuEntry::from(
        robofmu::models::mobile_flex_entry(&id, cfg),
    )))
}

fn main() {
    let every = |dopri: usize, sdirk: usize, long: usize| {
        vec![
            (adaptive("dopri45 1e-6", 1, 1e-6, 1e-9), dopri),
            (adaptive("dopri45 1e-4", 1, 1e-4, 1e-7), dopri),
            (adaptive("sdirk4 1e-6", 3, 1e-6, 1e-9), sdirk),
            (fixed("rk4 h=1e-4", 2, 1e-4), dopri),
            (fixed("rosw h=1e-3", 4, 1e-3), long),
            (fixed("rosw h=2.5e-4", 4, 2.5e-4), long),
            (fixed("rosw h=1e-4", 4, 1e-4), long),
            (fixed("rosw4 h=1e-3", 5, 1e-3), long),
            (fixed("rosw4 h=5e-4", 5, 5e-4), long),
        ]
    };
    // With the axial and torsional modes quasi-static the fastest mode left is bending
    // (below 2 kHz): explicit methods at larger steps become candidates.
    let quasi = |dopri: usize, long: usize| {
        vec![
            (adaptive("dopri45 1e-6", 1, 1e-6, 1e-9), dopri),
            (adaptive("dopri45 1e-4", 1, 1e-4, 1e-7), dopri),
            (fixed("rk4 h=2.5e-4", 2, 2.5e-4), long),
            (fixed("rk4 h=1e-4", 2, 1e-4), long),
            (fixed("rosw h=1e-3", 4, 1e-3), long),
            (fixed("rosw h=2.5e-4", 4, 2.5e-4), long),
            (fixed("rosw4 h=1e-3", 5, 1e-3), long),
            (fixed("rosw4 h=5e-4", 5, 5e-4), long),
        ]
    };
    // The PID system's motion (3 s at 1 ms, Gauss–Seidel): the solvers that can meet 1e-6.
    // The fixed-cost rows are timed over 10,000 steps (the arm holding its target after 3 s);
    // their accuracy is over the reference's 3 s.
    let pid_solvers = || {
        vec![
            (adaptive("dopri45 1e-6", 1, 1e-6, 1e-9), 3000),
            (adaptive("dopri45 1e-4", 1, 1e-4, 1e-7), 3000),
            (adaptive("dopri45 1e-3", 1, 1e-3, 1e-6), 3000),
            (adaptive("sdirk4 1e-6", 3, 1e-6, 1e-9), 3000),
            (fixed("rk4 h=1e-4", 2, 1e-4), 3000),
            (fixed("rosw h=1e-3", 4, 1e-3), 10_000),
            (fixed("rosw h=5e-4", 4, 5e-4), 10_000),
            (fixed("rosw h=2.5e-4", 4, 2.5e-4), 10_000),
            (fixed("rosw h=1e-4", 4, 1e-4), 10_000),
            (fixed("rosw4 h=1e-3", 5, 1e-3), 10_000),
            (fixed("rosw4 h=5e-4", 5, 5e-4), 10_000),
        ]
    };
    let pid_system = |arm: &systems::FlexArm| -> &'static systems::System {
        Box::leak(Box::new(
            systems::mobile_flex_pid(arm).expect("a flexible PID system"),
        ))
    };
    let mobile_flex3_pid = Motion::Pid(pid_system(&systems::MOBILE_FLEX3));
    let case = |label: &str, entry, quasi_static, motion, reference_steps, solvers| Case {
        label: label.into(),
        entry,
        quasi_static,
        motion,
        reference_steps,
        solvers,
    };
    let open = Motion::OpenLoop;
    let cases = [
        case(
            "MobileFlex2",
            shipped("MobileFlex2"),
            false,
            open,
            3000,
            every(10_000, 3000, 10_000),
        ),
        case(
            "MobileFlex2pid",
            shipped("MobileFlex2"),
            false,
            Motion::Pid(pid_system(&systems::MOBILE_FLEX2)),
            3000,
            pid_solvers(),
        ),
        case(
            "MobileFlex3pid",
            shipped("MobileFlex3"),
            false,
            mobile_flex3_pid,
            3000,
            pid_solvers(),
        ),
        case(
            "MobileFlex3pidqs",
            shipped("MobileFlex3"),
            true,
            mobile_flex3_pid,
            3000,
            pid_solvers(),
        ),
        case(
            "MobileFlex3",
            shipped("MobileFlex3"),
            false,
            open,
            1000,
            every(300, 50, 10_000),
        ),
        case(
            "MobileFlex3qs",
            shipped("MobileFlex3"),
            true,
            open,
            1000,
            quasi(1000, 10_000),
        ),
        case(
            "(4,2)",
            generated(4, 2),
            false,
            open,
            300,
            every(100, 20, 2000),
        ),
        case(
            "(4,2)qs",
            generated(4, 2),
            true,
            open,
            300,
            quasi(300, 2000),
        ),
        case(
            "(6,3)",
            generated(6, 3),
            false,
            open,
            100,
            every(50, 10, 500),
        ),
        case("(6,3)qs", generated(6, 3), true, open, 100, quasi(100, 500)),
    ];
    let only = std::env::var("ROBOFMU_RT_CASE").ok();
    let solver_only = std::env::var("ROBOFMU_RT_SOLVER").ok();
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average at start: {}", load.trim());
    println!(
        "{:<12} {:<14} {:>6} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>6} {:>11} {:>11} {:>7}",
        "config",
        "solver",
        "steps",
        "median µs",
        "p99.9 µs",
        "worst µs",
        "cpu worst",
        "own med",
        "own worst",
        "RTF",
        "evals",
        "ee err m",
        "q err rad",
        "over s"
    );
    for c in cases
        .iter()
        .filter(|c| only.as_ref().is_none_or(|o| *o == c.label))
    {
        let tight = adaptive("ref", 1, 1e-10, 1e-13);
        let reference = run(c.entry, &tight, c.quasi_static, c.motion, c.reference_steps);
        let check = run(
            c.entry,
            &adaptive("ref", 1, 1e-9, 1e-12),
            c.quasi_static,
            c.motion,
            c.reference_steps,
        );
        let (ree, rq) = deviation(&check, &reference);
        if c.quasi_static {
            // The model error: the quasi-static model's reference against the dynamic one.
            let dynamic = run(c.entry, &tight, false, c.motion, c.reference_steps);
            let (mee, mq) = deviation(&reference, &dynamic);
            println!(
                "{:<12} quasi-static axial/torsion against the dynamic modes (both dopri45 rel 1e-10) over {} s: ee {mee:.2e} m, q {mq:.2e} rad",
                c.label,
                dynamic.ee.len().min(reference.ee.len()) as f64 * H,
            );
        }
        println!(
            "{:<12} {} states; reference dopri45 rel 1e-10 over {} s; its uncertainty (rel 1e-9 against it): ee {ree:.1e} m, q {rq:.1e} rad{}",
            c.label,
            c.entry.interface.n_states,
            c.reference_steps as f64 * H,
            reference.failure.as_deref().map(|f| format!(" REFERENCE FAILED: {f}")).unwrap_or_default()
        );
        for (s, steps) in c.solvers.iter().filter(|(s, _)| {
            solver_only
                .as_ref()
                .is_none_or(|o| s.name.starts_with(o.as_str()))
        }) {
            let r = run(c.entry, s, c.quasi_static, c.motion, *steps);
            let (med, p999, worst) = percentiles(&r.seconds);
            let (_, _, cpu_worst) = percentiles(&r.cpu_seconds);
            let own = if r.own_seconds.is_empty() {
                ["-".to_string(), "-".to_string()]
            } else {
                let (own_med, _, own_worst) = percentiles(&r.own_seconds);
                [own_med, own_worst].map(|t| format!("{:.1}", t * 1e6))
            };
            let (ee, q) = deviation(&r, &reference);
            let over = r.ee.len().min(reference.ee.len()) as f64 * H;
            println!(
                "{:<12} {:<14} {:>6} {:>11.1} {:>11.1} {:>11.1} {:>11.1} {:>11} {:>11} {:>9.2} {:>6} {:>11.2e} {:>11.2e} {:>7.3}{}",
                c.label,
                s.name,
                r.seconds.len(),
                med * 1e6,
                p999 * 1e6,
                worst * 1e6,
                cpu_worst * 1e6,
                own[0],
                own[1],
                H / med,
                r.evaluations.map_or("-".into(), |n| n.to_string()),
                ee,
                q,
                over,
                r.failure
                    .as_deref()
                    .map(|f| format!("  {f}"))
                    .unwrap_or_default()
            );
        }
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("load average at end: {}", load.trim());
}
