//! `packaging dynamics-probe`: the numbers of a serial-arm FMU's dynamics at arbitrary states,
//! for oracles outside Rust (tests/python/test_zoro1_pinocchio.py) and for the side-by-side
//! benchmark against Pinocchio (packaging/bench-vs-pinocchio.sh).
//!
//! The chain is the one the FMU itself builds: the model's `build` runs on the interface's
//! start values (overridden by `--set name=value`), so a script that reads the start values
//! from `dist/<Id>.fmu` and passes them here checks the same parameters the FMU uses.

use nalgebra::SVector;
use num_dual::Dual64;
use robofmu::cosim::interface::{Kind, Slot};
use robofmu::cosim::{Described, Model, Parameters};
use robofmu::dynamics::serial_chain::{ChainData, SerialChain};
use robofmu::models::rrr_arm::RrrArm;
use robofmu::models::serial_arm::{ArmKind, SerialArm};
use robofmu::models::zoro1::Zoro1;
use std::fmt::Write as _;
use std::time::Instant;

/// What to do with the chain.
pub enum Action<'a> {
    /// Per state row `q, qd, tau, qdd`: FK of frame N, J, RNEA(q, qd, qdd), M, ABA(q, qd, tau).
    Evaluate { states: &'a str },
    /// The chain as plain numbers (one row per joint), for the C++ benchmark.
    WriteModel,
    /// Median ns per `aba` call over the states' rows.
    Time { states: &'a str, rounds: usize },
    /// Per state row: ∂q̈/∂q, ∂q̈/∂qd, ∂q̈/∂tau (each N × N, row-major) by the chain's ABA in
    /// dual numbers, one column per evaluation (as the FMU's fmi2GetDirectionalDerivative);
    /// with `rounds`, instead the median ns per full Jacobian.
    Jacobian {
        states: &'a str,
        rounds: Option<usize>,
    },
}

/// Runs `action` on model `id` (a serial-arm FMU) with parameters `set`; returns the text to
/// print or write.
pub fn run(id: &str, set: &[String], action: Action) -> Result<String, String> {
    match id {
        "Zoro1" => with_arm::<_, 6>(describe::<Zoro1>(id), set, action),
        "RRRArm" => with_arm::<_, 3>(describe::<RrrArm>(id), set, action),
        _ => Err(format!(
            "dynamics-probe knows the serial arms Zoro1, RRRArm, not {id}"
        )),
    }
}

/// The model's interface and layout, declared as the FMU declares them (leaked: the model
/// borrows them for the life of the process, as the catalog's do).
fn describe<M: Model<Config = ()>>(id: &str) -> &'static Described<M> {
    Box::leak(Box::new(Described::new((), id, id, "dynamics probe")))
}

fn with_arm<A: ArmKind<N>, const N: usize>(
    d: &'static Described<SerialArm<A, N>>,
    set: &[String],
    action: Action,
) -> Result<String, String> {
    let mut values = d.interface.start_values();
    for s in set {
        let (n, v) = s
            .split_once('=')
            .ok_or_else(|| format!("--set {s}: expected name=value"))?;
        let vr = d
            .interface
            .value_reference(n)
            .ok_or_else(|| format!("--set {s}: no variable {n}"))?;
        let var = &d.interface.variables[vr as usize];
        match (&var.kind, var.slot) {
            (Kind::Real { .. }, Slot::RealParam(i)) => {
                values.real[i] = v.parse().map_err(|_| format!("--set {s}: not a number"))?
            }
            _ => return Err(format!("--set {s}: {n} is not a real parameter")),
        }
    }
    let p = Parameters {
        real: &values.real,
        int: &values.int,
        boolean: &values.boolean,
    };
    let model = SerialArm::<A, N>::build(&d.config, &d.layout, &p)?;
    let chain = model.chain();
    match action {
        Action::Evaluate { states } => evaluate(chain, &read_states::<N>(states)?),
        Action::WriteModel => Ok(model_table(chain)),
        Action::Time { states, rounds } => {
            let ns = time_aba(chain, &read_states::<N>(states)?, rounds);
            Ok(format!("{ns:.1}\n"))
        }
        Action::Jacobian { states, rounds } => {
            let states = read_states::<N>(states)?;
            let mut data = ChainData::<N, Dual64>::new();
            let mut jac = vec![[0.0; N]; 3 * N];
            if let Some(rounds) = rounds {
                let mut sink = 0.0;
                let mut v: Vec<f64> = (0..rounds.max(1))
                    .map(|_| {
                        let t = Instant::now();
                        for [q, qd, tau, _] in &states {
                            let r = aba_jacobian(chain, q, qd, tau, &mut data, &mut jac);
                            sink += r.map_or(0.0, |_| jac[3 * N - 1][N - 1]);
                        }
                        t.elapsed().as_nanos() as f64 / states.len() as f64
                    })
                    .collect();
                std::hint::black_box(sink);
                v.sort_by(f64::total_cmp);
                return Ok(format!("{:.1}\n", v[v.len() / 2]));
            }
            let mut out = String::new();
            for [q, qd, tau, _] in &states {
                aba_jacobian(chain, q, qd, tau, &mut data, &mut jac)?;
                let mut row = Vec::new();
                // Per block (q, qd, tau), row i = ∂q̈_i over the block's columns.
                for block in jac.chunks(N) {
                    for i in 0..N {
                        push_all(&mut row, block.iter().map(|col| col[i]));
                    }
                }
                writeln!(out, "{}", row.join(",")).unwrap();
            }
            Ok(out)
        }
    }
}

/// `jac[k][i] = ∂q̈_i/∂x_k` for x = (q, qd, tau): one ABA in `Dual64` per column k.
fn aba_jacobian<const N: usize>(
    chain: &SerialChain<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
    data: &mut ChainData<N, Dual64>,
    jac: &mut [[f64; N]],
) -> Result<(), String> {
    for (k, col) in jac.iter_mut().enumerate() {
        let seed = |v: &SVector<f64, N>, block: usize| {
            SVector::<Dual64, N>::from_fn(|i, _| {
                Dual64::new(v[i], if k == block * N + i { 1.0 } else { 0.0 })
            })
        };
        let a = chain
            .aba(&seed(q, 0), &seed(qd, 1), &seed(tau, 2), data)
            .map_err(|e| e.to_string())?;
        for (c, ai) in col.iter_mut().zip(a.iter()) {
            *c = ai.eps;
        }
    }
    Ok(())
}

type State<const N: usize> = [SVector<f64, N>; 4];

/// Rows of `4N` numbers (q, qd, tau, qdd), comma separated; a first line that does not parse
/// is a header.
fn read_states<const N: usize>(text: &str) -> Result<Vec<State<N>>, String> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let v: Result<Vec<f64>, _> = line.split(',').map(|s| s.trim().parse::<f64>()).collect();
        let v = match v {
            Ok(v) => v,
            Err(_) if k == 0 => continue,
            Err(e) => return Err(format!("states line {}: {e}", k + 1)),
        };
        if v.len() != 4 * N {
            return Err(format!(
                "states line {}: {} numbers, expected {} (q, qd, tau, qdd)",
                k + 1,
                v.len(),
                4 * N
            ));
        }
        out.push(std::array::from_fn(|b| {
            SVector::from_fn(|i, _| v[b * N + i])
        }));
    }
    Ok(out)
}

fn push_all(row: &mut Vec<String>, it: impl IntoIterator<Item = f64>) {
    row.extend(it.into_iter().map(|x| format!("{x:?}")));
}

/// One output row per state: `p[3], R[9] (row-major), J[6N] (row-major), rnea[N],
/// M[N·N] (row-major), aba[N]`.
fn evaluate<const N: usize>(chain: &SerialChain<N>, states: &[State<N>]) -> Result<String, String> {
    let mut data = ChainData::new();
    let mut out = String::new();
    for [q, qd, tau, qdd] in states {
        let mut row = Vec::new();
        let j = chain.jacobian(q, &mut data);
        let f = *data.frame(N).ok_or("no frame N")?;
        push_all(&mut row, f.pos.iter().copied());
        push_all(&mut row, (0..9).map(|k| f.rot[(k / 3, k % 3)]));
        push_all(&mut row, (0..6 * N).map(|k| j[(k / N, k % N)]));
        push_all(&mut row, chain.rnea(q, qd, qdd, &mut data).iter().copied());
        let m = chain.mass_matrix(q, &mut data);
        push_all(&mut row, (0..N * N).map(|k| m[(k / N, k % N)]));
        let a = chain
            .aba(q, qd, tau, &mut data)
            .map_err(|e| e.to_string())?;
        push_all(&mut row, a.iter().copied());
        writeln!(out, "{}", row.join(",")).unwrap();
    }
    Ok(out)
}

/// `N` rows `alpha a d theta_offset mass com_x com_y com_z Ixx Iyy Izz Ixy Ixz Iyz`
/// (modified DH rows; bodies as the chain holds them, about their centre of mass, payload
/// folded in) and a last row `gravity_x gravity_y gravity_z`.
fn model_table<const N: usize>(chain: &SerialChain<N>) -> String {
    let mut out = String::new();
    for (j, b) in chain.joints().iter().zip(chain.bodies()) {
        let i = &b.inertia_com;
        let nums = [
            j.alpha,
            j.a,
            j.d,
            j.theta_offset,
            b.mass,
            b.com.x,
            b.com.y,
            b.com.z,
            i[(0, 0)],
            i[(1, 1)],
            i[(2, 2)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 2)],
        ];
        let s: Vec<String> = nums.iter().map(|x| format!("{x:?}")).collect();
        writeln!(out, "{}", s.join(" ")).unwrap();
    }
    let g = chain.gravity();
    writeln!(out, "{:?} {:?} {:?}", g.x, g.y, g.z).unwrap();
    out
}

/// Median over `rounds` of the mean ns per `aba` call, cycling through the states; the same
/// scheme as benches/pinocchio/aba_bench.cpp.
fn time_aba<const N: usize>(chain: &SerialChain<N>, states: &[State<N>], rounds: usize) -> f64 {
    let mut data = ChainData::new();
    let mut sink = 0.0;
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..100 {
                for [q, qd, tau, _] in states {
                    let a = chain.aba(
                        std::hint::black_box(q),
                        std::hint::black_box(qd),
                        std::hint::black_box(tau),
                        &mut data,
                    );
                    sink += a.map_or(0.0, |a| a[0]);
                }
            }
            t.elapsed().as_nanos() as f64 / (100 * states.len()) as f64
        })
        .collect();
    std::hint::black_box(sink);
    v.sort_by(f64::total_cmp);
    v[rounds / 2]
}
