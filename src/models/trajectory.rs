//! `QuinticTrajectory3`, `QuinticTrajectory4`, `QuinticTrajectory6`: quintic point-to-point
//! references for N channels (the ZORO-1 paper, §2.4), a function of time only, so the FMU has no
//! continuous state. Channels are joint angles (rad) for serial arms; Cartesian users (the
//! parallel robots' platform poses) feed metres into the same variables.

use crate::control::quintic::{PathPoint, Quintic};
use crate::cosim::interface::{InterfaceBuilder, OutputRef, Parameters};
use crate::cosim::param_table::ParamTable;
use crate::cosim::StatelessModel;

/// Handles of the trajectory FMU's variables.
pub struct TrajectoryLayout<const N: usize> {
    params: ParamTable<Move<N>>,
    q_ref: [OutputRef; N],
    qd_ref: [OutputRef; N],
    qdd_ref: [OutputRef; N],
}

/// N independent quintic segments sharing start time and duration.
pub struct QuinticTrajectory<const N: usize> {
    segments: [Quintic; N],
    l: &'static TrajectoryLayout<N>,
}

/// (name suffix, unit, display unit, what) of position, rate and acceleration.
const DERIVATIVES: [(&str, &str, &str, &str); 3] = [
    ("q", "rad", "deg", "position"),
    ("qd", "rad/s", "deg/s", "rate"),
    ("qdd", "rad/s2", "deg/s2", "acceleration"),
];

const CARTESIAN: &str = "(rad; a Cartesian channel carries m, m/s, m/s2 in the same variable)";

/// The move by parameter: per channel the boundary values `[q, qd, qdd]` at the start
/// (`bounds[0]`) and at the end (`bounds[1]`), the start time and the duration.
struct Move<const N: usize> {
    bounds: [[[f64; 3]; N]; 2],
    t_start: f64,
    move_time: f64,
}

impl<const N: usize> Default for Move<N> {
    fn default() -> Self {
        Move {
            bounds: [[[0.0; 3]; N]; 2],
            t_start: 0.0,
            move_time: 1.0,
        }
    }
}

/// Declares the boundary parameters in the order q_start[1..N], q_end[1..N], qd_start,
/// qd_end, qdd_start, qdd_end, then `t_start` and `move_time`.
fn declare_move<const N: usize>(b: &mut InterfaceBuilder) -> ParamTable<Move<N>> {
    let mut t = ParamTable::<Move<N>>::new();
    for (k, (q, unit, display, what)) in DERIVATIVES.into_iter().enumerate() {
        for (side, end) in ["start", "end"].into_iter().enumerate() {
            for i in 0..N {
                t.real(
                    b,
                    &format!("{q}_{end}[{}]", i + 1),
                    &format!(
                        "{what} of channel {} at the {end} of the move {CARTESIAN}",
                        i + 1
                    ),
                    |d| d.unit(unit).display(display),
                    move |m| &mut m.bounds[side][i][k],
                );
            }
        }
    }
    t.real(
        b,
        "t_start",
        "time at which the move starts; the start state is held before it",
        |d| d.unit("s"),
        |m| &mut m.t_start,
    );
    t.real(
        b,
        "move_time",
        "duration of the move; the end state is held after t_start + move_time",
        |d| d.unit("s").min(0.0),
        |m| &mut m.move_time,
    );
    t
}

fn point([q, qd, qdd]: [f64; 3]) -> PathPoint {
    PathPoint { q, qd, qdd }
}

impl<const N: usize> StatelessModel for QuinticTrajectory<N> {
    type Config = ();
    type Layout = TrajectoryLayout<N>;

    fn declare(_: &(), b: &mut InterfaceBuilder) -> TrajectoryLayout<N> {
        let params = declare_move(b);
        let out = |b: &mut InterfaceBuilder, k: usize| -> [OutputRef; N] {
            let (q, unit, display, what) = DERIVATIVES[k];
            let what = format!("reference {what} of channel {{}} {CARTESIAN}");
            b.real_array(&format!("{q}_ref"), &what, |_, d| {
                d.unit(unit).display(display).output()
            })
        };
        let q_ref = out(b, 0);
        let qd_ref = out(b, 1);
        let qdd_ref = out(b, 2);
        b.default_experiment(2.0, 1e-3);
        TrajectoryLayout {
            params,
            q_ref,
            qd_ref,
            qdd_ref,
        }
    }

    fn build(
        _: &'static (),
        l: &'static TrajectoryLayout<N>,
        p: &Parameters,
    ) -> Result<Self, String> {
        let m = l.params.values(p);
        let (t0, duration) = (m.t_start, m.move_time);
        let mut segments = Vec::with_capacity(N);
        for i in 0..N {
            let seg = Quintic::new(
                i + 1,
                t0,
                duration,
                point(m.bounds[0][i]),
                point(m.bounds[1][i]),
            );
            segments.push(seg.map_err(|e| e.to_string())?);
        }
        let segments = segments
            .try_into()
            .map_err(|_| "channel count".to_string())?;
        Ok(QuinticTrajectory { segments, l })
    }

    fn outputs(&mut self, t: f64, _u: &[f64], y: &mut [f64]) -> Result<(), String> {
        let l = self.l;
        for (i, seg) in self.segments.iter().enumerate() {
            let p = seg.eval(t);
            y[l.q_ref[i].0] = p.q;
            y[l.qd_ref[i].0] = p.qd;
            y[l.qdd_ref[i].0] = p.qdd;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::{Described, Driven, Stateless, StepOutcome, Unit};

    /// The generic driver runs a model with no continuous state: it declares no solver,
    /// every step succeeds, the state stays empty and the outputs follow time.
    #[test]
    fn driver_runs_a_model_without_states() {
        let d: &'static Described<Stateless<QuinticTrajectory<3>>> = Box::leak(Box::new(
            Described::new((), "QuinticTrajectory3", "QuinticTrajectory3", ""),
        ));
        assert!(d.interface.value_reference("solver.method").is_none());
        let vr = |n: &str| d.interface.value_reference(n).unwrap() as usize;
        {
            let mut u = Driven::new(d);
            u.setup_experiment(None, 0.0, None);
            u.set_real(vr("q_end[2]"), 1.5).unwrap();
            u.set_real(vr("move_time"), 0.5).unwrap();
            u.exit_initialization().unwrap();
            assert_eq!(u.get_real(vr("q_ref[2]")).unwrap(), 0.0);
            let h = 1e-3;
            for k in 0..1000 {
                assert_eq!(u.do_step(k as f64 * h, h), StepOutcome::Ok);
            }
            assert!(u.state().x.is_empty());
            assert_eq!(u.get_real(vr("q_ref[2]")).unwrap(), 1.5);
            assert_eq!(u.get_real(vr("qd_ref[2]")).unwrap(), 0.0);
        }
    }
}
