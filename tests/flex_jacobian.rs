//! The exact directional derivatives of the flexible mobile manipulators (forward mode
//! through the Gibbs–Appell recursion, the Cholesky solve, the quasi-static passes and the
//! outputs) against central differences of the model's own f64 equations, and the
//! ModelStructure as their true sparsity: MobileFlex2, MobileFlex3 with its axial and
//! torsional modes dynamic and quasi-static, and a generated configuration (3 links, 2
//! bending modes each), at 50 random admissible states and inputs each.

use robofmu::cosim::interface::{Feedthrough, Slot};
use robofmu::cosim::{Interface, Unit};
use robofmu::models::mobile_flex::FlexConfig;
use robofmu::models::mobile_flex_entry;

/// SplitMix64, so that a failure replays from its seed.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in (-a, a).
    fn sym(&mut self, a: f64) -> f64 {
        a * (2.0 * self.unit() - 1.0)
    }
}

const SAMPLES: usize = 50;

/// The unknowns (state derivatives, then outputs: index into the unit's dx resp. y) with
/// their declared dependencies (states, inputs).
struct Unknown {
    name: String,
    derivative: Option<usize>,
    output: Option<usize>,
    states: Vec<usize>,
    inputs: Vec<usize>,
}

fn unknowns(iface: &Interface) -> Vec<Unknown> {
    iface
        .variables
        .iter()
        .filter_map(|v| {
            let (derivative, output) = match v.slot {
                Slot::Derivative(i) => (Some(i), None),
                Slot::Output(i) => (None, Some(i)),
                _ => return None,
            };
            Some(Unknown {
                name: v.name.clone(),
                derivative,
                output,
                states: v
                    .state_deps
                    .clone()
                    .unwrap_or_else(|| (0..iface.n_states).collect()),
                inputs: match &v.feedthrough {
                    Feedthrough::None => vec![],
                    Feedthrough::Inputs(l) => l.clone(),
                },
            })
        })
        .collect()
}

/// f and g at (x, u), unknowns in `unknowns` order.
fn eval(unit: &mut dyn Unit, iface: &Interface, ks: &[Unknown], x: &[f64], u: &[f64]) -> Vec<f64> {
    unit.set_continuous_states(x).unwrap();
    for (j, v) in u.iter().enumerate() {
        unit.set_real(iface.input_variable(j).unwrap(), *v).unwrap();
    }
    let mut dx = vec![0.0; iface.n_states];
    unit.state_derivatives(&mut dx).unwrap();
    let y: Vec<f64> = iface
        .outputs()
        .map(|(vr, _)| unit.get_real(vr).unwrap())
        .collect();
    ks.iter()
        .map(|k| match (k.derivative, k.output) {
            (Some(i), _) => dx[i],
            (_, Some(i)) => y[i],
            _ => unreachable!(),
        })
        .collect()
}

/// The directional derivative of f and g at (x, u) along (sx, su), unknowns in order.
#[allow(clippy::too_many_arguments)]
fn directional(
    unit: &mut dyn Unit,
    iface: &Interface,
    ks: &[Unknown],
    x: &[f64],
    u: &[f64],
    sx: &[f64],
    su: &[f64],
) -> Vec<f64> {
    unit.set_continuous_states(x).unwrap();
    for (j, v) in u.iter().enumerate() {
        unit.set_real(iface.input_variable(j).unwrap(), *v).unwrap();
    }
    let mut dx = vec![0.0; iface.n_states];
    let mut dy = vec![0.0; iface.n_outputs];
    unit.directional_derivative(sx, su, &mut dx, &mut dy)
        .unwrap();
    ks.iter()
        .map(|k| match (k.derivative, k.output) {
            (Some(i), _) => dx[i],
            (_, Some(i)) => dy[i],
            _ => unreachable!(),
        })
        .collect()
}

/// Typical size of each state, by its name: joint angles and rates of order 1, modal
/// amplitudes of the millimetre order their loads give (their rates 100 times that), the
/// platform's pose metres and radians, the energy integrals joules.
fn state_scales(iface: &Interface, cfg: &FlexConfig) -> Vec<f64> {
    let n = cfg.links.len();
    let mut theta_scale = Vec::new();
    for m in &cfg.links {
        theta_scale.push(1.0);
        theta_scale.extend(std::iter::repeat_n(1e-4, m.total()));
    }
    let nt = theta_scale.len();
    assert_eq!(nt, n + cfg.total_modes());
    (0..iface.n_states)
        .map(|s| {
            let name = &iface.variables[iface.state_variable(s).unwrap()].name;
            if let Some(k) = name.strip_prefix("state.theta[") {
                let k: usize = k.trim_end_matches(']').parse().unwrap();
                theta_scale[k - 1]
            } else if let Some(k) = name.strip_prefix("state.u[") {
                let k: usize = k.trim_end_matches(']').parse().unwrap();
                if k <= nt {
                    theta_scale[k - 1] * if theta_scale[k - 1] < 1.0 { 100.0 } else { 1.0 }
                } else {
                    0.5
                }
            } else {
                1.0
            }
        })
        .collect()
}

struct Case {
    label: &'static str,
    cfg: FlexConfig,
    quasi_static: bool,
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            label: "MobileFlex2",
            cfg: FlexConfig::mobile_flex2(),
            quasi_static: false,
        },
        Case {
            label: "MobileFlex3",
            cfg: FlexConfig::mobile_flex3(),
            quasi_static: false,
        },
        Case {
            label: "MobileFlex3 quasi-static",
            cfg: FlexConfig::mobile_flex3(),
            quasi_static: true,
        },
        Case {
            label: "generated 3 links x 2 modes",
            cfg: FlexConfig::parse("by=1,1,2;bz=1,1,0;ax=0,0,0;tor=0,0,0").unwrap(),
            quasi_static: false,
        },
    ]
}

/// Along 50 random directions at 50 random states (every state and input seeded, each
/// with its typical size), the exact directional derivative equals the central difference
/// (f(x + h s) - f(x - h s)) / 2h of the f64 equations with h = 1e-4. Its truncation error
/// h²|f'''|/6 is ~2e-9 of the unknown's scale (the direction is of the states' typical
/// sizes, so the third derivative along it is of the order of the unknown); its rounding is
/// κε/h, with κ ≈ 1e4 the amplification of the evaluation's rounding by the solve with the
/// stiff-mode inertia matrix (measured: the disagreement grows as 1/h below h = 1e-4, to
/// 2.5e-7 at h = 1e-5), so ≈ 2e-8; the rounding of |f| itself, 4ε|f|/h, is taken off as a
/// bound. Asserted: the difference is at most 1e-6 of the unknown's scale (its largest
/// |derivative| over the samples). Measured worst (printed): 1e-7.
#[test]
fn directional_derivatives_equal_central_differences_of_the_f64_equations() {
    const H: f64 = 1e-4;
    const TOL: f64 = 1e-6;
    for case in cases() {
        let e = mobile_flex_entry("FlexJacobian", case.cfg.clone());
        let iface = e.interface;
        assert!(iface.provides_directional_derivative, "{}", case.label);
        let ks = unknowns(iface);
        let mut unit = e.instantiate();
        let qs = iface
            .value_reference("model.quasi_static_axial_torsion")
            .unwrap();
        unit.set_boolean(qs as usize, case.quasi_static).unwrap();
        unit.exit_initialization().unwrap();
        let scales = state_scales(iface, &case.cfg);
        let mut rng = Rng(0xf1e7 + iface.n_states as u64 + case.quasi_static as u64);
        let mut rows = Vec::new();
        for _ in 0..SAMPLES {
            let (x, u) = random_point(&mut rng, iface, &scales);
            let sx: Vec<f64> = scales.iter().map(|s| rng.sym(*s)).collect();
            let su: Vec<f64> = u.iter().map(|_| rng.sym(1.0)).collect();
            let dd = directional(unit.as_mut(), iface, &ks, &x, &u, &sx, &su);
            let shifted = |d: f64| {
                let xp: Vec<f64> = x.iter().zip(&sx).map(|(a, s)| a + d * s).collect();
                let up: Vec<f64> = u.iter().zip(&su).map(|(a, s)| a + d * s).collect();
                (xp, up)
            };
            let (xp, up) = shifted(H);
            let plus = eval(unit.as_mut(), iface, &ks, &xp, &up);
            let (xm, um) = shifted(-H);
            let minus = eval(unit.as_mut(), iface, &ks, &xm, &um);
            rows.push((dd, plus, minus));
        }
        let mut worst = (0.0_f64, String::new());
        for (k, unknown) in ks.iter().enumerate() {
            let scale = rows
                .iter()
                .fold(0.0_f64, |m, (dd, _, _)| m.max(dd[k].abs()));
            for (dd, plus, minus) in &rows {
                let fd = (plus[k] - minus[k]) / (2.0 * H);
                let rounding = 4.0 * f64::EPSILON * plus[k].abs().max(minus[k].abs()) / H;
                let err = ((dd[k] - fd).abs() - rounding).max(0.0);
                assert!(
                    dd[k].is_finite() && err <= TOL * scale,
                    "{}: d {} = {} but central difference {fd} (scale {scale})",
                    case.label,
                    unknown.name,
                    dd[k]
                );
                if scale > 0.0 && err / scale > worst.0 {
                    worst = (err / scale, unknown.name.clone());
                }
            }
        }
        println!(
            "{}: worst disagreement {:.1e} of the unknown's scale ({})",
            case.label, worst.0, worst.1
        );
    }
}

/// A random admissible point: joint angles in ±1 rad, modal amplitudes of their typical
/// size, platform anywhere, rates moderate, torques in ±2 N·m.
fn random_point(rng: &mut Rng, iface: &Interface, scales: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let x = scales.iter().map(|s| rng.sym(*s)).collect();
    let u = (0..iface.n_inputs).map(|_| rng.sym(2.0)).collect();
    (x, u)
}

/// Column by column (each state and input seeded alone) at 50 random points: every entry
/// the ModelStructure declares independent is 0 to rounding, and every declared dependency is
/// nonzero at some point (for the configurations with axial or torsional modes, at a point
/// of one of the two modes, dynamic or quasi-static: the structure is the union of both).
#[test]
fn model_structure_is_the_true_sparsity_of_the_directional_derivatives() {
    // Per configuration (its spec): which (unknown, known) entries were non-zero somewhere.
    type Seen = Vec<Vec<bool>>;
    let mut by_config: Vec<(String, Seen, Vec<Unknown>)> = Vec::new();
    for case in cases() {
        let e = mobile_flex_entry("FlexJacobian", case.cfg.clone());
        let iface = e.interface;
        let ks = unknowns(iface);
        let mut unit = e.instantiate();
        let qs = iface
            .value_reference("model.quasi_static_axial_torsion")
            .unwrap();
        unit.set_boolean(qs as usize, case.quasi_static).unwrap();
        unit.exit_initialization().unwrap();
        let scales = state_scales(iface, &case.cfg);
        let (ns, ni) = (iface.n_states, iface.n_inputs);
        let mut seen = vec![vec![false; ns + ni]; ks.len()];
        let mut rng = Rng(0x5ba5 + ns as u64 + case.quasi_static as u64);
        for _ in 0..SAMPLES {
            let (x, u) = random_point(&mut rng, iface, &scales);
            let cols: Vec<Vec<f64>> = (0..ns + ni)
                .map(|j| {
                    let mut sx = vec![0.0; ns];
                    let mut su = vec![0.0; ni];
                    if j < ns {
                        sx[j] = 1.0;
                    } else {
                        su[j - ns] = 1.0;
                    }
                    directional(unit.as_mut(), iface, &ks, &x, &u, &sx, &su)
                })
                .collect();
            for (k, unknown) in ks.iter().enumerate() {
                let row_max = cols.iter().map(|c| c[k].abs()).fold(0.0, f64::max);
                // Derivative rows mix elastic forces with small velocity products: there any
                // non-zero counts; an output acts above the rounding of its row.
                let floor = if unknown.derivative.is_some() {
                    0.0
                } else {
                    1e-9 * row_max
                };
                for (j, col) in cols.iter().enumerate() {
                    let declared = if j < ns {
                        unknown.states.contains(&j)
                    } else {
                        unknown.inputs.contains(&(j - ns))
                    };
                    let known = known_name(iface, j);
                    // Undeclared: 0, or the rounding of a cancellation the declaration
                    // works out (a height through joint 1's turn about the vertical).
                    assert!(
                        declared || col[k].abs() <= 1e-14 * row_max.max(1.0),
                        "{}: {} is declared independent of {known}, but its derivative is {}",
                        case.label,
                        unknown.name,
                        col[k]
                    );
                    seen[k][j] |= col[k].abs() > floor;
                }
            }
        }
        let key = case.cfg.spec();
        match by_config.iter_mut().find(|(s, _, _)| *s == key) {
            Some((_, acc, _)) => {
                for (a, s) in acc.iter_mut().zip(&seen) {
                    for (a, s) in a.iter_mut().zip(s) {
                        *a |= *s;
                    }
                }
            }
            None => by_config.push((key, seen, ks)),
        }
    }
    let mut all_unseen = Vec::new();
    for (spec, seen, ks) in &by_config {
        let e = mobile_flex_entry("FlexJacobian", FlexConfig::parse(spec).unwrap());
        let iface = e.interface;
        let ns = iface.n_states;
        let load = quasi_static_load(&FlexConfig::parse(spec).unwrap(), ns);
        let mut unseen = Vec::new();
        for (k, unknown) in ks.iter().enumerate() {
            let declared = unknown
                .states
                .iter()
                .copied()
                .chain(unknown.inputs.iter().map(|i| ns + i));
            for j in declared {
                // An output that sees quasi-static modes lists their whole load (every
                // dynamic Θ and u, v_A, φ̇ and every input): which of them loads which mode
                // depends on the pose, and the declaration does not work it out.
                let excused = unknown.output.is_some() && load.contains(&j);
                if !seen[k][j] && !excused {
                    unseen.push(format!("{} on {}", unknown.name, known_name(iface, j)));
                }
            }
        }
        if !unseen.is_empty() {
            all_unseen.push(format!("{spec}: {unseen:#?}"));
        }
    }
    assert!(
        all_unseen.is_empty(),
        "declared but zero at every sampled point: {all_unseen:#?}"
    );
}

/// The knowns (states, then inputs at `ns + i`) that load the quasi-static modes of `cfg`,
/// in the state order of the MobileFlex FMUs (Θ, pose, wheels, u, energies): none without
/// axial or torsional modes.
fn quasi_static_load(cfg: &FlexConfig, ns: usize) -> Vec<usize> {
    if cfg.links.iter().all(|m| m.axial + m.torsion == 0) {
        return Vec::new();
    }
    let nt: usize = cfg.links.iter().map(|m| 1 + m.total()).sum();
    let mut load = Vec::new();
    let mut k = 0;
    for m in &cfg.links {
        for j in 0..1 + m.bending_y + m.bending_z {
            load.extend([k + j, nt + 5 + k + j]);
        }
        k += 1 + m.total();
    }
    load.extend([2 * nt + 5, 2 * nt + 6]);
    load.extend((0..cfg.links.len() + 2).map(|i| ns + i));
    load
}

fn known_name(iface: &Interface, j: usize) -> String {
    let vr = if j < iface.n_states {
        iface.state_variable(j).unwrap()
    } else {
        iface.input_variable(j - iface.n_states).unwrap()
    };
    iface.variables[vr].name.clone()
}
