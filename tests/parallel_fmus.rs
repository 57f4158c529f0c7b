//! The parallel-robot FMUs through the co-simulation unit interface (what the C ABI
//! forwards to), against the dynamics crate as oracle: controllers at their start values,
//! sensed vs exact feedback on random states, inverse dynamics against the robot's own
//! accelerations, and the quaternion kept unit by accept_state.

use robofmu::cosim::Unit;
use robofmu::dynamics::gough_stewart::{home_pose, GoughStewart, GsWorkspace};
use robofmu::dynamics::quattro::{Quattro, QuattroParams};

fn unit(id: &str) -> Box<dyn Unit> {
    robofmu::catalog()
        .iter()
        .find(|e| e.interface.model_identifier == id)
        .unwrap_or_else(|| panic!("{id} is not in the catalog"))
        .instantiate()
}

fn vr(u: &dyn Unit, name: &str) -> usize {
    u.interface()
        .value_reference(name)
        .unwrap_or_else(|| panic!("{} has no variable {name}", u.interface().model_identifier))
        as usize
}

fn get(u: &mut dyn Unit, name: &str) -> f64 {
    let r = vr(u, name);
    u.get_real(r).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn set(u: &mut dyn Unit, name: &str, v: f64) {
    let r = vr(u, name);
    u.set_real(r, v)
        .unwrap_or_else(|e| panic!("{name} = {v}: {e}"));
}

fn init(u: &mut dyn Unit, params: &[(&str, f64)]) {
    u.setup_experiment(Some(1e-10), 0.0, None);
    for (n, v) in params {
        set(u, n, *v);
    }
    u.exit_initialization().unwrap();
}

/// splitmix64 in [a, b).
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        a + (b - a) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn names(pattern: &[&str], n: usize) -> Vec<String> {
    (1..=n)
        .flat_map(|i| {
            pattern
                .iter()
                .map(move |p| p.replace("{i}", &i.to_string()))
        })
        .collect()
}

fn gs_legs() -> Vec<String> {
    let mut v = names(&["leg[{i}].q"], 6);
    v.extend(names(&["leg[{i}].qd"], 6));
    v.extend(names(
        &["leg[{i}].u[1]", "leg[{i}].u[2]", "leg[{i}].u[3]"],
        6,
    ));
    v.extend(names(
        &["leg[{i}].ud[1]", "leg[{i}].ud[2]", "leg[{i}].ud[3]"],
        6,
    ));
    v
}

fn q_legs() -> Vec<String> {
    let mut v = names(&["q[{i}]"], 4);
    v.extend(names(&["qd[{i}]"], 4));
    v.extend(names(
        &[
            "forearm[{i}].x[1]",
            "forearm[{i}].x[2]",
            "forearm[{i}].x[3]",
        ],
        4,
    ));
    v.extend(names(
        &[
            "forearm[{i}].xd[1]",
            "forearm[{i}].xd[2]",
            "forearm[{i}].xd[3]",
        ],
        4,
    ));
    v
}

const GS_POSE: [&str; 13] = [
    "pose.p[1]",
    "pose.p[2]",
    "pose.p[3]",
    "pose.quat[1]",
    "pose.quat[2]",
    "pose.quat[3]",
    "pose.quat[4]",
    "twist.v[1]",
    "twist.v[2]",
    "twist.v[3]",
    "twist.w[1]",
    "twist.w[2]",
    "twist.w[3]",
];
const Q_POSE: [&str; 8] = [
    "pose.p[1]",
    "pose.p[2]",
    "pose.p[3]",
    "pose.theta",
    "twist.v[1]",
    "twist.v[2]",
    "twist.v[3]",
    "twist.wz",
];

#[test]
fn controllers_start_at_the_holding_forces() {
    // Every controller input starts at the robot's home signals: with nothing connected the
    // controllers command the static forces of the dynamics crate.
    let gs = GoughStewart::default();
    let hold = gs
        .static_forces(&mut GsWorkspace::new(), &home_pose())
        .unwrap();
    for id in [
        "InverseDynamicsGoughStewart",
        "ComputedTorqueGoughStewart",
        "SensorCTGoughStewart",
    ] {
        let mut c = unit(id);
        init(c.as_mut(), &[]);
        for (i, h) in hold.iter().enumerate() {
            let f = get(c.as_mut(), &format!("f[{}]", i + 1));
            assert!((f - h).abs() < 1e-9, "{id}: f[{}] = {f}, hold {}", i + 1, h);
        }
    }
    let q = Quattro::new(QuattroParams::default()).unwrap();
    let hold = q
        .static_torques(&mut q.workspace(), &q.home_pose())
        .unwrap();
    for id in [
        "InverseDynamicsQuattro",
        "ComputedTorqueQuattro",
        "SensorCTQuattro",
    ] {
        let mut c = unit(id);
        init(c.as_mut(), &[]);
        for (i, h) in hold.iter().enumerate() {
            let t = get(c.as_mut(), &format!("tau[{}]", i + 1));
            assert!(
                (t - h).abs() < 1e-9,
                "{id}: tau[{}] = {t}, hold {}",
                i + 1,
                h
            );
        }
    }
}

/// Robot at a random state, both computed-torque controllers fed from it with the same
/// reference: the forces agree (the eq. 56 estimate is exact for exact data), and the
/// inverse-dynamics FMU's forces for a random twist rate produce that rate in the robot.
fn sensed_equals_exact(
    robot: &str,
    pose0: &[(&str, f64, f64)],
    reference: &[&str],
    act: &[String],
    legs: &[String],
    pose: &[&str],
    rates: &[&str],
) {
    let mut rng = Rng(7);
    let (mut worst_f, mut worst_acc): (f64, f64) = (0.0, 0.0);
    for _ in 0..20 {
        let params: Vec<(&str, f64)> = pose0
            .iter()
            .map(|(n, lo, hi)| (*n, rng.uniform(*lo, *hi)))
            .collect();
        let mut r = unit(robot);
        init(r.as_mut(), &params);
        let mut sensed = unit(&format!("SensorCT{robot}"));
        let mut exact = unit(&format!("ComputedTorque{robot}"));
        let mut id = unit(&format!("InverseDynamics{robot}"));
        init(sensed.as_mut(), &[]);
        init(exact.as_mut(), &[]);
        init(id.as_mut(), &[]);
        for n in reference {
            // A reference near home (coordinates) or near rest (rates).
            let v = get(sensed.as_mut(), n) + rng.uniform(-0.02, 0.02);
            set(sensed.as_mut(), n, v);
            set(exact.as_mut(), n, v);
        }
        for n in legs {
            let v = get(r.as_mut(), n);
            set(sensed.as_mut(), n, v);
        }
        for n in pose {
            let v = get(r.as_mut(), n);
            set(exact.as_mut(), n, v);
            set(id.as_mut(), n, v);
        }
        let acc: Vec<f64> = rates.iter().map(|_| rng.uniform(-2.0, 2.0)).collect();
        for (n, a) in rates.iter().zip(&acc) {
            set(id.as_mut(), &format!("twist_dot.{n}"), *a);
        }
        for n in act {
            let fs = get(sensed.as_mut(), n);
            let fe = get(exact.as_mut(), n);
            worst_f = worst_f.max((fs - fe).abs() / fe.abs().max(1.0));
            let fi = get(id.as_mut(), n);
            set(r.as_mut(), n, fi);
        }
        for (n, a) in rates.iter().zip(&acc) {
            worst_acc = worst_acc.max((get(r.as_mut(), &format!("twist_dot.{n}")) - a).abs());
        }
    }
    println!("{robot}: sensed vs exact forces (relative) {worst_f:.2e}; inverse dynamics → robot acceleration {worst_acc:.2e}");
    assert!(worst_f < 1e-9, "sensed vs exact {worst_f:e}");
    assert!(worst_acc < 1e-9, "ID round trip {worst_acc:e}");
}

#[test]
fn gough_stewart_sensed_feedback_equals_exact_and_inverse_dynamics_inverts_the_robot() {
    let reference: Vec<String> = ["p", "rpy", "pd", "rpyd", "pdd", "rpydd"]
        .iter()
        .flat_map(|b| (1..=3).map(move |k| format!("ref.{b}[{k}]")))
        .collect();
    let reference: Vec<&str> = reference.iter().map(String::as_str).collect();
    sensed_equals_exact(
        "GoughStewart",
        &[
            ("pose0.p[1]", -0.05, 0.05),
            ("pose0.p[2]", -0.05, 0.05),
            ("pose0.p[3]", 0.55, 0.65),
            ("pose0.rpy[1]", -0.1, 0.1),
            ("pose0.rpy[2]", -0.1, 0.1),
            ("pose0.rpy[3]", -0.1, 0.1),
            ("twist0.v[1]", -0.2, 0.2),
            ("twist0.v[2]", -0.2, 0.2),
            ("twist0.v[3]", -0.2, 0.2),
            ("twist0.w[1]", -0.5, 0.5),
            ("twist0.w[2]", -0.5, 0.5),
            ("twist0.w[3]", -0.5, 0.5),
        ],
        &reference,
        &names(&["f[{i}]"], 6),
        &gs_legs(),
        &GS_POSE,
        &["v[1]", "v[2]", "v[3]", "w[1]", "w[2]", "w[3]"],
    );
}

#[test]
fn quattro_sensed_feedback_equals_exact_and_inverse_dynamics_inverts_the_robot() {
    let z = Quattro::new(QuattroParams::default())
        .unwrap()
        .home_height();
    let reference: Vec<String> = [
        "p[1]", "p[2]", "p[3]", "theta", "pd[1]", "pd[2]", "pd[3]", "thetad", "pdd[1]", "pdd[2]",
        "pdd[3]", "thetadd",
    ]
    .iter()
    .map(|n| format!("ref.{n}"))
    .collect();
    let reference: Vec<&str> = reference.iter().map(String::as_str).collect();
    sensed_equals_exact(
        "Quattro",
        &[
            ("pose0.p[1]", -0.08, 0.08),
            ("pose0.p[2]", -0.08, 0.08),
            ("pose0.p[3]", z - 0.08, z + 0.08),
            ("pose0.theta", -0.3, 0.3),
            ("twist0.v[1]", -0.5, 0.5),
            ("twist0.v[2]", -0.5, 0.5),
            ("twist0.v[3]", -0.5, 0.5),
            ("twist0.wz", -1.0, 1.0),
        ],
        &reference,
        &names(&["tau[{i}]"], 4),
        &q_legs(),
        &Q_POSE,
        &["v[1]", "v[2]", "v[3]", "wz"],
    );
}

#[test]
fn gough_stewart_quaternion_stays_unit_in_the_state() {
    // accept_state renormalises the state's quaternion on every accepted step: after many
    // adaptive steps of a tumbling motion (g = 0, no forces) its norm is 1 to rounding.
    let mut r = unit("GoughStewart");
    init(
        r.as_mut(),
        &[
            ("g", 0.0),
            ("twist0.w[1]", 0.3),
            ("twist0.w[2]", -0.2),
            ("twist0.w[3]", 0.5),
            // The forces start at the holding forces; this motion is force-free.
            ("f[1]", 0.0),
            ("f[2]", 0.0),
            ("f[3]", 0.0),
            ("f[4]", 0.0),
            ("f[5]", 0.0),
            ("f[6]", 0.0),
        ],
    );
    let mut worst: f64 = 0.0;
    let mut t = 0.0;
    for _ in 0..50 {
        assert_eq!(r.do_step(t, 0.01), robofmu::cosim::StepOutcome::Ok);
        t += 0.01;
        let x = r.state().x;
        let n = (x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]).sqrt();
        worst = worst.max((n - 1.0).abs());
    }
    println!("|quat| - 1 in the state after 50 steps: {worst:.1e}");
    assert!(worst < 1e-15);
    assert!(
        get(r.as_mut(), "pose.rpy[3]").abs() > 0.1,
        "the platform must have turned"
    );
}
