//! Tests of the tree engine against ground truth it does not share code with: the serial
//! chain engine (DH recursions with their own elementary steps) on chains described as
//! trees, energy balance and momentum conservation along integrated motions, Newton–Euler
//! of a single free body in closed form, the identities between RNEA, CRBA and ABA, and
//! exact derivatives by dual numbers (∂aba/∂τ = M⁻¹, ∂rnea/∂a = M).

use super::description::*;
use super::*;
use crate::dynamics::arms::{rrr_arm, zoro1, zoro1_default, RrrParams};
use crate::dynamics::rigid_body::{rot_x, DhConvention, Frame, RigidBody};
use crate::dynamics::serial_chain::test_support::{random_rows, Rng};
use crate::dynamics::serial_chain::{ChainData, JointDrive, JointType, SerialChain};
use nalgebra::{DVector, Matrix3, Vector3};
use num_dual::Dual64;
use std::f64::consts::{FRAC_PI_2, PI};

/// `rotation_rpy`, checked: its angles give the rotation back.
fn rpy_of(r: &Matrix3<f64>) -> [f64; 3] {
    let rpy = rotation_rpy(r);
    let back = pose_frame(&Pose { xyz: [0.0; 3], rpy }).rot;
    assert!(
        (back - r).amax() < 1e-14,
        "rpy round trip {}",
        (back - r).amax()
    );
    rpy
}

fn pose(f: &Frame) -> Pose {
    Pose {
        xyz: f.pos.into(),
        rpy: rpy_of(&f.rot),
    }
}

fn inertial(b: &RigidBody) -> Option<Inertial> {
    let i = &b.inertia_com;
    Some(Inertial {
        mass: b.mass,
        com: b.com.into(),
        inertia: [
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)],
        ],
    })
}

fn link(name: &str, inertial: Option<Inertial>) -> Link {
    Link {
        name: name.into(),
        inertial,
        visuals: vec![],
    }
}

fn joint(name: &str, kind: JointKind, parent: usize, child: usize, origin: &Frame) -> Joint {
    Joint {
        name: name.into(),
        kind,
        parent,
        child,
        origin: pose(origin),
        axis: [0.0, 0.0, 1.0],
        limit: None,
        damping: 0.0,
        friction: 0.0,
        armature: 0.0,
        mimic: None,
    }
}

fn robot(root: RootJoint, links: Vec<Link>, joints: Vec<Joint>, gravity: f64) -> RobotDescription {
    RobotDescription {
        format: FORMAT_VERSION,
        name: "test".into(),
        root,
        root_link: 0,
        gravity,
        links,
        joints,
        frames: vec![],
        source: "test".into(),
    }
}

/// A DH chain as a tree. Every moving link frame is the joint frame turned by a constant
/// `q_rot[i]`, so the URDF axis is `q_rot[i]ᵀ e_z` (any direction) and the origins carry the
/// compensating rotations. Modified DH: link i is the DH frame i turned by q_rot[i].
/// Standard DH: the moving link is the joint frame (DH frame i − 1 turned by q_i), and DH
/// frame i, carrying body i, is its child through a fixed joint: a test of the merge.
/// Returns the description and, for each joint, (index of the link that is DH frame i,
/// the rotation of that link's frame relative to DH frame i).
fn chain_as_tree<const N: usize>(
    chain: &SerialChain<N>,
    q_rot: &[Matrix3<f64>; N],
) -> (RobotDescription, Vec<(usize, Matrix3<f64>)>) {
    let g = chain.gravity();
    assert!(
        g.x == 0.0 && g.y == 0.0 && g.z <= 0.0,
        "tree gravity is along -z"
    );
    let mut links = vec![link("base", None)];
    let mut joints = Vec::new();
    let mut dh_links = Vec::new();
    let mut prev_link = 0;
    // Rotation of prev_link's frame relative to the DH frame it stands for.
    let mut prev_rot = Matrix3::identity();
    for (i, &q) in q_rot.iter().enumerate() {
        let row = chain.joints()[i];
        let kind = match row.kind {
            JointType::Revolute => JointKind::Revolute,
            JointType::Prismatic => JointKind::Prismatic,
        };
        let body = chain.bodies()[i];
        let axis: [f64; 3] = (q.transpose() * Vector3::z()).into();
        let frame_at_zero = row.transform(chain.convention(), 0.0);
        match chain.convention() {
            DhConvention::Modified => {
                let origin = Frame::rotation(prev_rot.transpose()) * frame_at_zero;
                let origin = origin * Frame::rotation(q);
                links.push(link(
                    &format!("l{i}"),
                    inertial(&body.transformed(&Frame::rotation(q.transpose()))),
                ));
                let mut j = joint(&format!("j{i}"), kind, prev_link, links.len() - 1, &origin);
                j.axis = axis;
                j.armature = chain.drives()[i].armature;
                joints.push(j);
                prev_link = links.len() - 1;
                prev_rot = q;
                dh_links.push((prev_link, q));
            }
            DhConvention::Standard => {
                let origin = Frame::rotation(prev_rot.transpose() * q);
                links.push(link(&format!("m{i}"), None));
                let mut j = joint(&format!("j{i}"), kind, prev_link, links.len() - 1, &origin);
                j.axis = axis;
                j.armature = chain.drives()[i].armature;
                joints.push(j);
                let moving = links.len() - 1;
                links.push(link(&format!("dh{i}"), inertial(&body)));
                let fixed = Frame::rotation(q.transpose()) * frame_at_zero;
                joints.push(joint(
                    &format!("f{i}"),
                    JointKind::Fixed,
                    moving,
                    links.len() - 1,
                    &fixed,
                ));
                prev_link = links.len() - 1;
                prev_rot = Matrix3::identity();
                dh_links.push((prev_link, prev_rot));
            }
        }
    }
    (robot(RootJoint::Fixed, links, joints, -g.z), dh_links)
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// Rotations that make the URDF axis ±x, ±y, ±z or a random direction.
fn axis_rotations(rng: &mut Rng, k: usize) -> Matrix3<f64> {
    match k % 7 {
        0 => Matrix3::identity(),
        1 => rot_x(PI),
        2 => rot_x(FRAC_PI_2),
        3 => rot_x(-FRAC_PI_2),
        4 => Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
        5 => Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0),
        _ => rng.rotation(),
    }
}

/// A DH chain with random rows and bodies, gravity along −z and armature only (friction is
/// not the engine's: the FMU model adds it).
fn random_dh_chain<const N: usize>(
    rng: &mut Rng,
    convention: DhConvention,
    kinds: [JointType; N],
) -> SerialChain<N> {
    let joints = random_rows(rng, kinds);
    let bodies = std::array::from_fn(|_| rng.body());
    let drives = std::array::from_fn(|_| JointDrive {
        armature: rng.uniform(0.0, 0.05),
        ..JointDrive::default()
    });
    let g = Vector3::new(0.0, 0.0, -9.81);
    SerialChain::new(convention, joints, bodies, drives, Frame::identity(), g).unwrap()
}

/// FK, RNEA, M, ABA and energies of `chain` and of the same chain as a tree, at random
/// states; returns the worst relative difference.
fn compare_with_chain<const N: usize>(rng: &mut Rng, chain: &SerialChain<N>) -> f64 {
    let mut worst: f64 = 0.0;
    for k in 0..4 {
        let q_rot: [Matrix3<f64>; N] = std::array::from_fn(|i| axis_rotations(rng, i + k));
        let (desc, dh_links) = chain_as_tree(chain, &q_rot);
        let tree = KinematicTree::new(&desc).unwrap();
        assert_eq!((tree.nq(), tree.nv()), (N, N));
        let mut data = TreeData::new(&tree);
        let mut cd = ChainData::new();
        for _ in 0..5 {
            let (q, qd, qdd) = (rng.svec::<N>(3.0), rng.svec::<N>(2.0), rng.svec::<N>(5.0));
            let tau_c = chain.rnea(&q, &qd, &qdd, &mut cd);
            let tau_t = tree.rnea(q.as_slice(), qd.as_slice(), qdd.as_slice(), &mut data);
            worst = worst.max(rel(tau_t, tau_c.as_slice()));
            let m_c = chain.mass_matrix(&q, &mut cd);
            let m_t = tree.mass_matrix(q.as_slice(), &mut data);
            worst = worst.max(rel(m_t.as_slice(), m_c.as_slice()));
            let a_c = chain.aba(&q, &qd, &tau_c, &mut cd).unwrap();
            let a_t = tree
                .aba(q.as_slice(), qd.as_slice(), tau_c.as_slice(), &mut data)
                .unwrap();
            worst = worst.max(rel(a_t, a_c.as_slice()));
            let t_c = chain.kinetic_energy(&q, &qd, &mut cd);
            let t_t = tree.kinetic_energy(q.as_slice(), qd.as_slice(), &mut data);
            let v_c = chain.potential_energy(&q, &mut cd);
            let v_t = tree.potential_energy(q.as_slice(), &mut data);
            worst = worst.max(rel(&[t_t, v_t], &[t_c, v_c]));
            chain.forward_kinematics(&q, &mut cd);
            tree.forward_kinematics(q.as_slice(), &mut data);
            for (i, &(l, r)) in dh_links.iter().enumerate() {
                let (rot, pos) = tree.link_pose(&data, l);
                let f = cd.frame(i + 1).unwrap();
                worst = worst.max((rot * r.transpose() - f.rot).amax());
                worst = worst.max((pos - f.pos).amax());
            }
        }
    }
    worst
}

#[test]
fn chains_as_trees_match_the_serial_chain_engine() {
    use JointType::{Prismatic as P, Revolute as R};
    let mut rng = Rng(101);
    let mut worst: f64 = 0.0;
    worst = worst.max(compare_with_chain(
        &mut rng,
        &zoro1(&zoro1_default()).unwrap(),
    ));
    worst = worst.max(compare_with_chain(
        &mut rng,
        &rrr_arm(&RrrParams::default()).unwrap(),
    ));
    for conv in [DhConvention::Standard, DhConvention::Modified] {
        for _ in 0..3 {
            let chain = random_dh_chain(&mut rng, conv, [R, P, R, R, P, R, R]);
            worst = worst.max(compare_with_chain(&mut rng, &chain));
        }
    }
    eprintln!("tree vs serial chain: {worst:e}");
    assert!(worst < 1e-12, "worst relative difference {worst:e}");
}

/// A random inertial: a box-like body with offset centre of mass (see `Rng::body`).
fn random_inertial(rng: &mut Rng) -> Option<Inertial> {
    inertial(&rng.body())
}

/// A random unit axis: ±x, ±y, ±z half the time (the exact-permutation path), else any.
fn random_axis(rng: &mut Rng) -> [f64; 3] {
    let k = (rng.next() * 12.0) as usize;
    if k < 6 {
        let mut a = [0.0; 3];
        a[k % 3] = if k < 3 { 1.0 } else { -1.0 };
        a
    } else {
        rng.vec3(1.0).normalize().into()
    }
}

/// A random branching tree of `n` moving joints (revolute, continuous, prismatic) and some
/// fixed joints, random axes and origins (some at multiples of 90°), massless links behind
/// fixed joints, random armature.
fn random_tree(rng: &mut Rng, n: usize, root: RootJoint) -> RobotDescription {
    let mut links = vec![link("base", random_inertial(rng))];
    let mut joints = Vec::new();
    let mut moving = 0;
    while moving < n {
        let parent = (rng.next() * links.len() as f64) as usize;
        let kind = match (rng.next() * 5.0) as usize {
            0 => JointKind::Fixed,
            1 => JointKind::Continuous,
            2 => JointKind::Prismatic,
            _ => JointKind::Revolute,
        };
        let quarter = |rng: &mut Rng| (rng.next() * 4.0).floor() * FRAC_PI_2 - PI;
        let rpy = if rng.next() < 0.4 {
            [quarter(rng), quarter(rng), quarter(rng)]
        } else {
            [
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-3.0, 3.0),
            ]
        };
        let inertial = if kind == JointKind::Fixed && rng.next() < 0.5 {
            None
        } else {
            random_inertial(rng)
        };
        links.push(link(&format!("link{}", links.len()), inertial));
        joints.push(Joint {
            name: format!("joint{}", joints.len()),
            kind,
            parent,
            child: links.len() - 1,
            origin: Pose {
                xyz: rng.vec3(0.3).into(),
                rpy,
            },
            axis: random_axis(rng),
            limit: None,
            damping: 0.0,
            friction: 0.0,
            armature: if rng.next() < 0.3 {
                rng.uniform(0.0, 0.05)
            } else {
                0.0
            },
            mimic: None,
        });
        if kind.moves() {
            moving += 1;
        }
    }
    let frames = (0..links.len()).collect();
    RobotDescription {
        frames,
        ..robot(root, links, joints, 9.81)
    }
}

/// A random state: q (unit quaternion for a free root), v, and a vector of size nv.
fn random_state(rng: &mut Rng, tree: &KinematicTree) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut q: Vec<f64> = (0..tree.nq()).map(|_| rng.uniform(-2.0, 2.0)).collect();
    tree.normalize(&mut q);
    let v = (0..tree.nv()).map(|_| rng.uniform(-2.0, 2.0)).collect();
    let x = (0..tree.nv()).map(|_| rng.uniform(-5.0, 5.0)).collect();
    (q, v, x)
}

#[test]
fn random_trees_rnea_crba_aba_agree_and_mass_matrix_is_spd() {
    let mut rng = Rng(202);
    let (mut w_rt, mut w_m, mut w_t) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..8 {
        let root = if k % 2 == 0 {
            RootJoint::Fixed
        } else {
            RootJoint::Free
        };
        let desc = random_tree(&mut rng, 24, root);
        let tree = KinematicTree::new(&desc).unwrap();
        let nv = tree.nv();
        assert_eq!(nv, 24 + if k % 2 == 0 { 0 } else { 6 });
        let mut data = TreeData::new(&tree);
        for _ in 0..5 {
            let (q, v, a) = random_state(&mut rng, &tree);
            let tau = tree.rnea(&q, &v, &a, &mut data).to_vec();
            let back = tree.aba(&q, &v, &tau, &mut data).unwrap().to_vec();
            w_rt = w_rt.max(rel(&back, &a));
            let m = tree.mass_matrix(&q, &mut data).clone();
            assert!(m == m.transpose(), "M is symmetric by construction");
            let eig = m.clone().symmetric_eigen().eigenvalues;
            assert!(eig.min() > 0.0, "M not positive definite: {}", eig.min());
            // CRBA against RNEA: M a + h = rnea(a).
            let h = DVector::from_column_slice(tree.nonlinear_effects(&q, &v, &mut data));
            let ma = &m * DVector::from_column_slice(&a) + h;
            w_m = w_m.max(rel(ma.as_slice(), &tau));
            // Kinetic energy from the bodies against ½ vᵀ M v.
            let vv = DVector::from_column_slice(&v);
            let t = tree.kinetic_energy(&q, &v, &mut data);
            w_t = w_t.max((t - 0.5 * vv.dot(&(&m * &vv))).abs() / t);
        }
    }
    eprintln!("aba(rnea) {w_rt:e}, M a + h vs rnea {w_m:e}, T vs vᵀMv/2 {w_t:e}");
    assert!(w_rt < 1e-10 && w_m < 1e-12 && w_t < 1e-12);
}

/// Total mechanical energy T + V.
fn energy(tree: &KinematicTree, data: &mut TreeData<f64>, q: &[f64], v: &[f64]) -> f64 {
    tree.kinetic_energy(q, v, data) + tree.potential_energy(q, data)
}

/// One RK4 step of (q, v) under constant efforts `tau`, with the work W = ∫ vᵀ τ dt as a
/// third state; the quaternion is renormalised after the step.
fn rk4_step(
    tree: &KinematicTree,
    data: &mut TreeData<f64>,
    x: &mut (Vec<f64>, Vec<f64>, f64),
    tau: &[f64],
    h: f64,
) {
    let mut f = |q: &[f64], v: &[f64]| {
        let mut qd = vec![0.0; tree.nq()];
        tree.q_dot(q, v, &mut qd);
        let a = tree.aba(q, v, tau, data).unwrap().to_vec();
        let p: f64 = v.iter().zip(tau).map(|(a, b)| a * b).sum();
        (qd, a, p)
    };
    let add = |x: &[f64], d: &[f64], s: f64| -> Vec<f64> {
        x.iter().zip(d).map(|(a, b)| a + s * b).collect()
    };
    let (q, v) = (&x.0, &x.1);
    let k1 = f(q, v);
    let k2 = f(&add(q, &k1.0, h / 2.0), &add(v, &k1.1, h / 2.0));
    let k3 = f(&add(q, &k2.0, h / 2.0), &add(v, &k2.1, h / 2.0));
    let k4 = f(&add(q, &k3.0, h), &add(v, &k3.1, h));
    let comb = |x: &[f64], a: &[f64], b: &[f64], c: &[f64], d: &[f64]| -> Vec<f64> {
        (0..x.len())
            .map(|i| x[i] + h / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]))
            .collect()
    };
    x.0 = comb(q, &k1.0, &k2.0, &k3.0, &k4.0);
    x.1 = comb(v, &k1.1, &k2.1, &k3.1, &k4.1);
    x.2 += h / 6.0 * (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2);
    tree.normalize(&mut x.0);
}

#[test]
fn energy_balance_under_random_efforts_fixed_and_free_root() {
    let mut rng = Rng(303);
    for root in [RootJoint::Fixed, RootJoint::Free] {
        let desc = random_tree(&mut rng, 8, root);
        let tree = KinematicTree::new(&desc).unwrap();
        let mut data = TreeData::new(&tree);
        let (q, v, _) = random_state(&mut rng, &tree);
        let tau: Vec<f64> = (0..tree.nv()).map(|_| rng.uniform(-2.0, 2.0)).collect();
        let e0 = energy(&tree, &mut data, &q, &v);
        let mut x = (q, v, 0.0);
        let (h, steps) = (2e-4, 1000);
        let mut scale = e0.abs();
        for _ in 0..steps {
            rk4_step(&tree, &mut data, &mut x, &tau, h);
            scale = scale.max(x.2.abs());
        }
        let e1 = energy(&tree, &mut data, &x.0, &x.1);
        let residual = (e1 - e0 - x.2).abs() / scale;
        eprintln!(
            "{root:?}: E1 - E0 = {:e}, work = {:e}, residual {residual:e}",
            e1 - e0,
            x.2
        );
        // RK4 at h = 0.2 ms on motions of ~10 rad/s: local error ~ (ω h)^5, far below this.
        assert!(x.2.abs() > 1e-3 * scale, "the efforts did work");
        assert!(residual < 1e-8, "{root:?}: energy residual {residual:e}");
    }
}

/// Spatial momentum of the whole tree in the world frame about the world origin, from the
/// free-root rows of M: (linear, angular).
fn world_momentum(
    tree: &KinematicTree,
    data: &mut TreeData<f64>,
    q: &[f64],
    v: &[f64],
) -> [f64; 6] {
    let m = tree.mass_matrix(q, data);
    let p = m.rows(0, 6) * DVector::from_column_slice(v);
    let (qw, qx, qy, qz) = (q[3], q[4], q[5], q[6]);
    let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(qw, qx, qy, qz))
        .to_rotation_matrix()
        .into_inner();
    let lin = r * Vector3::new(p[0], p[1], p[2]);
    let ang = r * Vector3::new(p[3], p[4], p[5]) + Vector3::new(q[0], q[1], q[2]).cross(&lin);
    [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
}

#[test]
fn free_floating_tree_without_gravity_conserves_momentum() {
    let mut rng = Rng(404);
    let mut desc = random_tree(&mut rng, 10, RootJoint::Free);
    desc.gravity = 0.0;
    let tree = KinematicTree::new(&desc).unwrap();
    let mut data = TreeData::new(&tree);
    let (q, v, _) = random_state(&mut rng, &tree);
    // Internal joint efforts only: the root gets no wrench.
    let mut tau: Vec<f64> = (0..tree.nv()).map(|_| rng.uniform(-1.0, 1.0)).collect();
    tau[..6].fill(0.0);
    let h0 = world_momentum(&tree, &mut data, &q, &v);
    let q0 = q.clone();
    let mut x = (q, v, 0.0);
    for _ in 0..500 {
        rk4_step(&tree, &mut data, &mut x, &tau, 2e-4);
    }
    let h1 = world_momentum(&tree, &mut data, &x.0, &x.1);
    let moved = rel(&x.0, &q0);
    let drift = rel(&h1, &h0);
    eprintln!("momentum drift {drift:e} (h0 = {h0:?})");
    assert!(moved > 1e-3, "the tree moved");
    assert!(drift < 1e-9, "momentum drift {drift:e}");
}

#[test]
fn single_free_body_follows_newton_euler() {
    // A body with its centre of mass at the body origin: v̇ = f/m − ω × v + Rᵀ g,
    // ω̇ = I⁻¹ (n − ω × I ω), all in body coordinates (Newton–Euler in a moving frame).
    let mut rng = Rng(505);
    for _ in 0..20 {
        let b = rng.body();
        let b = RigidBody::new(b.mass, Vector3::zeros(), b.inertia_com).unwrap();
        let desc = robot(
            RootJoint::Free,
            vec![link("body", inertial(&b))],
            vec![],
            9.81,
        );
        let tree = KinematicTree::new(&desc).unwrap();
        let mut data = TreeData::new(&tree);
        let (q, v, tau) = random_state(&mut rng, &tree);
        let a = tree.aba(&q, &v, &tau, &mut data).unwrap().to_vec();
        let r = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            q[3], q[4], q[5], q[6],
        ))
        .to_rotation_matrix()
        .into_inner();
        let (lin, w) = (
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        );
        let (f, n) = (
            Vector3::new(tau[0], tau[1], tau[2]),
            Vector3::new(tau[3], tau[4], tau[5]),
        );
        let g = r.transpose() * Vector3::new(0.0, 0.0, -9.81);
        let lin_dot = f / b.mass - w.cross(&lin) + g;
        let i = b.inertia_com;
        let w_dot = i.try_inverse().unwrap() * (n - w.cross(&(i * w)));
        let expected = [lin_dot.x, lin_dot.y, lin_dot.z, w_dot.x, w_dot.y, w_dot.z];
        let e = rel(&a, &expected);
        assert!(e < 1e-12, "free body: {e:e}");
        let tau_back = tree.rnea(&q, &v, &a, &mut data);
        assert!(rel(tau_back, &tau) < 1e-12);
    }
}

#[test]
fn q_dot_integrates_the_free_root_pose() {
    // ṗ = R v_lin and q̇ = ½ q ⊗ (0, ω): a constant body twist moves the root on a helix;
    // after a short time the pose equals the exponential of the twist in closed form.
    let b = RigidBody::new(
        1.0,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.1)),
    )
    .unwrap();
    let desc = robot(RootJoint::Free, vec![link("b", inertial(&b))], vec![], 0.0);
    let tree = KinematicTree::new(&desc).unwrap();
    let v = [0.3, 0.0, 0.0, 0.0, 0.0, 2.0];
    let mut q = tree.neutral();
    let h = 1e-4;
    let mut qd = vec![0.0; 7];
    for _ in 0..10000 {
        // Midpoint rule: second order, good to ~1e-8 here.
        tree.q_dot(&q, &v, &mut qd);
        let mid: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + 0.5 * h * b).collect();
        tree.q_dot(&mid, &v, &mut qd);
        q.iter_mut().zip(&qd).for_each(|(a, b)| *a += h * b);
        tree.normalize(&mut q);
    }
    // Turning at 2 rad/s about z while moving at 0.3 m/s along body x: a circle of radius
    // 0.15 m; after 1 s the angle is 2 rad.
    let (t, r) = (2.0f64, 0.15);
    let expected = [
        r * t.sin(),
        r * (1.0 - t.cos()),
        0.0,
        (t / 2.0).cos(),
        0.0,
        0.0,
        (t / 2.0).sin(),
    ];
    let e = rel(&q, &expected);
    assert!(e < 1e-7, "pose after 1 s: {q:?} vs {expected:?} ({e:e})");
}

#[test]
fn dual_numbers_give_inverse_mass_matrix_and_mass_matrix() {
    let mut rng = Rng(606);
    for root in [RootJoint::Fixed, RootJoint::Free] {
        let desc = random_tree(&mut rng, 12, root);
        let tree = KinematicTree::new(&desc).unwrap();
        let dual = tree.cast::<Dual64>();
        let mut data = TreeData::new(&tree);
        let mut dd = TreeData::new(&dual);
        let (q, v, tau) = random_state(&mut rng, &tree);
        let nv = tree.nv();
        let m = tree.mass_matrix(&q, &mut data).clone();
        let m_inv = m.clone().cholesky().unwrap().inverse();
        let qd: Vec<Dual64> = q.iter().map(|&x| Dual64::from(x)).collect();
        let vd: Vec<Dual64> = v.iter().map(|&x| Dual64::from(x)).collect();
        let a = tree.aba(&q, &v, &tau, &mut data).unwrap().to_vec();
        let (mut e_inv, mut e_m, mut e_re) = (0.0f64, 0.0f64, 0.0f64);
        for j in 0..nv {
            let seed = |x: &[f64]| -> Vec<Dual64> {
                x.iter()
                    .enumerate()
                    .map(|(i, &x)| Dual64::new(x, if i == j { 1.0 } else { 0.0 }))
                    .collect()
            };
            let out = dual.aba(&qd, &vd, &seed(&tau), &mut dd).unwrap();
            let col: Vec<f64> = out.iter().map(|x| x.eps).collect();
            let re: Vec<f64> = out.iter().map(|x| x.re).collect();
            e_inv = e_inv.max(rel(&col, m_inv.column(j).as_slice()));
            e_re = e_re.max(rel(&re, &a));
            let out = dual.rnea(&qd, &vd, &seed(&a), &mut dd);
            let col: Vec<f64> = out.iter().map(|x| x.eps).collect();
            e_m = e_m.max(rel(&col, m.column(j).as_slice()));
        }
        eprintln!("{root:?}: dABA/dtau vs M^-1 {e_inv:e}, dRNEA/da vs M {e_m:e}, re {e_re:e}");
        // The real parts are the f64 evaluation up to rounding (the dual Cholesky of the free
        // root's 6×6 block rounds differently).
        assert!(e_inv < 1e-12 && e_m < 1e-12 && e_re < 1e-14);
    }
}

#[test]
fn gravity_efforts_are_the_gradient_of_the_potential() {
    // rnea(q, 0, 0) = ∂V/∂q, derivatives exact by dual numbers.
    let mut rng = Rng(707);
    let desc = random_tree(&mut rng, 20, RootJoint::Fixed);
    let tree = KinematicTree::new(&desc).unwrap();
    let dual = tree.cast::<Dual64>();
    let mut data = TreeData::new(&tree);
    let mut dd = TreeData::new(&dual);
    let (q, _, _) = random_state(&mut rng, &tree);
    let zero = vec![0.0; tree.nv()];
    let g = tree.rnea(&q, &zero, &zero, &mut data).to_vec();
    let grad: Vec<f64> = (0..tree.nq())
        .map(|j| {
            let qd: Vec<Dual64> = q
                .iter()
                .enumerate()
                .map(|(i, &x)| Dual64::new(x, if i == j { 1.0 } else { 0.0 }))
                .collect();
            dual.potential_energy(&qd, &mut dd).eps
        })
        .collect();
    let e = rel(&g, &grad);
    assert!(e < 1e-12, "g(q) vs dV/dq: {e:e}");
}

#[test]
fn fixed_joints_merge_into_the_parent_body_and_keep_their_frames() {
    // Link b2 fixed to b1 with an offset: the tree equals one with b2's mass added to b1
    // (parallel-axis theorem, by `RigidBody::combined`), and b2's frame is b1's · offset.
    let mut rng = Rng(808);
    let (b1, b2) = (rng.body(), rng.body());
    let off = Frame::new(rng.rotation(), rng.vec3(0.5));
    let o1 = Frame::new(rng.rotation(), rng.vec3(0.5));
    let mut j1 = joint("j1", JointKind::Revolute, 0, 1, &o1);
    j1.axis = rng.vec3(1.0).normalize().into();
    let split = robot(
        RootJoint::Fixed,
        vec![
            link("base", None),
            link("b1", inertial(&b1)),
            link("b2", inertial(&b2)),
        ],
        vec![j1.clone(), joint("fix", JointKind::Fixed, 1, 2, &off)],
        9.81,
    );
    let merged = robot(
        RootJoint::Fixed,
        vec![
            link("base", None),
            link("b1", inertial(&b1.combined(&b2.transformed(&off)))),
        ],
        vec![j1],
        9.81,
    );
    let (ts, tm) = (
        KinematicTree::new(&split).unwrap(),
        KinematicTree::new(&merged).unwrap(),
    );
    let (mut ds, mut dm) = (TreeData::new(&ts), TreeData::new(&tm));
    for _ in 0..5 {
        let (q, v, a) = random_state(&mut rng, &ts);
        let e = rel(ts.rnea(&q, &v, &a, &mut ds), tm.rnea(&q, &v, &a, &mut dm));
        assert!(e < 1e-13, "{e:e}");
        ts.forward_kinematics(&q, &mut ds);
        let (r1, p1) = ts.link_pose(&ds, 1);
        let (r2, p2) = ts.link_pose(&ds, 2);
        assert!((r1 * off.rot - r2).amax() < 1e-14 && (r1 * off.pos + p1 - p2).amax() < 1e-14);
    }
    assert_eq!(ts.link_index("b2"), Some(2));
}

#[test]
fn aba_reports_a_vanishing_pivot() {
    // A revolute joint whose subtree is a point mass on its axis has no inertia about it:
    // the description passes (the subtree has mass) but the pivot is zero.
    let p = RigidBody::point_mass(1.0, Vector3::new(0.0, 0.0, 0.3)).unwrap();
    let desc = robot(
        RootJoint::Fixed,
        vec![link("base", None), link("tip", inertial(&p))],
        vec![joint("spin", JointKind::Revolute, 0, 1, &Frame::identity())],
        9.81,
    );
    let tree = KinematicTree::new(&desc).unwrap();
    let mut data = TreeData::new(&tree);
    let e = tree.aba(&[0.1], &[0.0], &[1.0], &mut data).unwrap_err();
    assert_eq!(
        e,
        TreeError::SingularInertia {
            joint: "spin".into()
        }
    );
    assert!(e.to_string().contains("joint spin"));
    // With armature the joint has inertia: qdd = τ / armature.
    let mut desc = desc;
    desc.joints[0].armature = 0.5;
    let tree = KinematicTree::new(&desc).unwrap();
    let a = tree.aba(&[0.1], &[0.0], &[1.0], &mut data).unwrap();
    assert!((a[0] - 2.0).abs() < 1e-15);
    // A non-finite input is reported, not returned.
    let e = tree
        .aba(&[0.1], &[f64::NAN], &[1.0], &mut data)
        .unwrap_err();
    assert!(matches!(e, TreeError::NonFiniteAcceleration { .. }), "{e}");
}

#[test]
fn every_validation_error_names_its_element() {
    let good = || {
        let b = Some(Inertial {
            mass: 1.0,
            com: [0.0, 0.0, 0.1],
            inertia: [0.01, 0.0, 0.0, 0.01, 0.0, 0.01],
        });
        robot(
            RootJoint::Fixed,
            vec![link("base", None), link("a", b), link("b", b)],
            vec![
                joint("ja", JointKind::Revolute, 0, 1, &Frame::identity()),
                joint("jb", JointKind::Prismatic, 1, 2, &Frame::identity()),
            ],
            9.81,
        )
    };
    assert!(KinematicTree::new(&good()).is_ok());
    let check = |edit: &dyn Fn(&mut RobotDescription), expect: TreeError, words: &str| {
        let mut d = good();
        edit(&mut d);
        let e = KinematicTree::new(&d).unwrap_err();
        assert_eq!(e, expect);
        assert!(e.to_string().contains(words), "{e} lacks {words}");
    };
    check(
        &|d| d.root_link = 3,
        TreeError::RootIndex { index: 3, links: 3 },
        "root link index 3",
    );
    check(
        &|d| d.joints[1].child = 7,
        TreeError::LinkIndex {
            joint: "jb".into(),
            field: "child",
            index: 7,
            links: 3,
        },
        "joint jb: child link index 7",
    );
    check(
        &|d| d.joints[0].parent = 9,
        TreeError::LinkIndex {
            joint: "ja".into(),
            field: "parent",
            index: 9,
            links: 3,
        },
        "joint ja: parent",
    );
    check(
        &|d| d.frames = vec![1, 5],
        TreeError::FrameIndex {
            position: 1,
            index: 5,
            links: 3,
        },
        "frame 1",
    );
    check(
        &|d| d.joints[1].child = 1,
        TreeError::TwoParents {
            link: "a".into(),
            first: "ja".into(),
            second: "jb".into(),
        },
        "link a is the child of two joints, ja and jb",
    );
    check(
        &|d| d.joints[1].child = 0,
        TreeError::RootIsChild {
            link: "base".into(),
            joint: "jb".into(),
        },
        "root link base",
    );
    check(
        &|d| {
            // a → b → a, detached from the root.
            d.joints[0].parent = 2;
            d.joints[0].child = 1;
            d.joints[1].parent = 1;
            d.joints[1].child = 2;
        },
        TreeError::Cycle {
            joints: vec!["ja".into(), "jb".into()],
        },
        "closed loop",
    );
    check(
        &|d| d.joints.swap(0, 1),
        TreeError::ParentAfterChild {
            joint: "jb".into(),
            parent: "a".into(),
        },
        "parents must come before children",
    );
    check(
        &|d| d.links.push(link("lost", None)),
        TreeError::Disconnected {
            link: "lost".into(),
            root: "base".into(),
        },
        "link lost is not connected",
    );
    check(
        &|d| d.joints[0].axis = [0.0, 0.0, 0.0],
        TreeError::InvalidAxis {
            joint: "ja".into(),
            norm: 0.0,
        },
        "joint ja: axis",
    );
    check(
        &|d| d.joints[1].axis = [0.0, 2.0, 0.0],
        TreeError::InvalidAxis {
            joint: "jb".into(),
            norm: 2.0,
        },
        "unit vector",
    );
    check(
        &|d| d.joints[1].axis = [0.0, f64::NAN, 0.0],
        TreeError::NonFinite {
            element: "joint jb axis".into(),
        },
        "joint jb axis has a non-finite number",
    );
    check(
        &|d| d.joints[0].origin.rpy[1] = f64::INFINITY,
        TreeError::NonFinite {
            element: "joint ja origin".into(),
        },
        "joint ja origin",
    );
    check(
        &|d| d.gravity = f64::NAN,
        TreeError::NonFinite {
            element: "gravity".into(),
        },
        "gravity",
    );
    check(
        &|d| d.joints[0].armature = -1.0,
        TreeError::NegativeDrive {
            joint: "ja".into(),
            field: "armature",
            value: -1.0,
        },
        "joint ja: armature = -1 must be >= 0",
    );
    let body_error = |edit: &dyn Fn(&mut Inertial), words: &str| {
        let mut d = good();
        edit(d.links[2].inertial.as_mut().unwrap());
        let e = KinematicTree::new(&d).unwrap_err();
        assert!(
            matches!(e, TreeError::InvalidBody { ref link, .. } if link == "b"),
            "{e}"
        );
        assert!(e.to_string().contains(words), "{e} lacks {words}");
    };
    body_error(&|i| i.mass = -2.0, "link b: mass = -2 must be >= 0");
    body_error(
        &|i| i.com[2] = f64::NAN,
        "link b: com has a non-finite entry",
    );
    body_error(&|i| i.inertia[0] = -0.01, "positive semidefinite");
    body_error(
        &|i| i.inertia = [0.01, 0.0, 0.0, 0.01, 0.0, 0.05],
        "triangle inequality",
    );
    check(
        &|d| d.links[2].inertial = None,
        TreeError::MasslessSubtree { joint: "jb".into() },
        "joint jb moves a massless subtree",
    );
    check(
        &|d| {
            d.links[1].inertial = None;
            d.links[2].inertial = None;
        },
        TreeError::MasslessSubtree { joint: "jb".into() },
        "massless subtree",
    );
    // A massless link whose subtree carries mass is fine (as in Pinocchio).
    let mut d = good();
    d.links[1].inertial = None;
    assert!(KinematicTree::new(&d).is_ok());
    // A free root carrying nothing is refused with the root joint's name.
    let mut d = good();
    d.root = RootJoint::Free;
    d.links.iter_mut().for_each(|l| l.inertial = None);
    d.joints[0].armature = 1.0;
    d.joints[1].armature = 1.0;
    assert_eq!(
        KinematicTree::new(&d).unwrap_err(),
        TreeError::MasslessSubtree {
            joint: ROOT_JOINT_NAME.into()
        }
    );
}

#[test]
fn f64_and_dual_evaluations_agree_and_sizes_follow_the_root() {
    let mut rng = Rng(1001);
    let desc = random_tree(&mut rng, 6, RootJoint::Free);
    let tree = KinematicTree::new(&desc).unwrap();
    assert_eq!((tree.nq(), tree.nv()), (13, 12));
    assert_eq!(tree.joint_names()[0], ROOT_JOINT_NAME);
    let dual = tree.cast::<Dual64>();
    let (mut d, mut dd) = (TreeData::new(&tree), TreeData::new(&dual));
    let (q, v, _) = random_state(&mut rng, &tree);
    let m = tree.mass_matrix(&q, &mut d).clone();
    let qd: Vec<Dual64> = q.iter().map(|&x| Dual64::from(x)).collect();
    let md = dual.mass_matrix(&qd, &mut dd).map(|x| x.re);
    assert_eq!(m, md);
    let t = tree.kinetic_energy(&q, &v, &mut d);
    let vd: Vec<Dual64> = v.iter().map(|&x| Dual64::from(x)).collect();
    assert_eq!(t, dual.kinetic_energy(&qd, &vd, &mut dd).re);
}

/// Column `j` of the Jacobian of `f(q, v, x)` w.r.t. `[q, v, x]` by one dual evaluation.
fn dual_column(
    z: &[f64],
    j: usize,
    nq: usize,
    nv: usize,
    mut f: impl FnMut(&[Dual64], &[Dual64], &[Dual64]) -> Vec<f64>,
) -> Vec<f64> {
    let s: Vec<Dual64> = z
        .iter()
        .enumerate()
        .map(|(i, &x)| Dual64::new(x, if i == j { 1.0 } else { 0.0 }))
        .collect();
    f(&s[..nq], &s[nq..nq + nv], &s[nq + nv..])
}

/// max |a − b| / max(1, max |b|) over a matrix given column by column.
fn rel_cols(a: &nalgebra::DMatrix<f64>, cols: &[Vec<f64>]) -> f64 {
    let scale = cols.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
    let mut e = 0.0f64;
    for (j, c) in cols.iter().enumerate() {
        for (i, x) in c.iter().enumerate() {
            e = e.max((a[(i, j)] - x).abs());
        }
    }
    e / scale
}

#[test]
fn analytic_rnea_and_aba_derivatives_match_dual_numbers() {
    // Random fixed-root trees (revolute, continuous and prismatic joints, arbitrary axes,
    // armature, merged fixed links) and the ZORO-1 chain as a tree: Carpentier & Mansard's
    // recursions against forward-mode duals of the engine's own RNEA and ABA, column by
    // column. Both are exact up to rounding along different recursions: 1e-12 of the scale
    // for RNEA's; ABA's go through M⁻¹, so 1e-14 of the scale times cond(M).
    let mut rng = Rng(1313);
    let mut trees: Vec<RobotDescription> = (0..12)
        .map(|k| random_tree(&mut rng, 3 + k, RootJoint::Fixed))
        .collect();
    let q_rot: [Matrix3<f64>; 6] = std::array::from_fn(|i| axis_rotations(&mut rng, i));
    let (zoro, _) = chain_as_tree(&zoro1(&zoro1_default()).unwrap(), &q_rot);
    trees.push(zoro);
    let (mut e_rq, mut e_rv, mut e_aq, mut e_av, mut e_at, mut e_tau, mut e_qdd) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for desc in &trees {
        let tree = KinematicTree::new(desc).unwrap();
        assert!(tree.has_analytic_derivatives());
        let dual = tree.cast::<Dual64>();
        let mut dd = TreeData::new(&dual);
        let mut data = TreeData::new(&tree);
        let mut d = AbaDerivatives::new(&tree);
        let n = tree.nv();
        for _ in 0..20 {
            let (q, v, x) = random_state(&mut rng, &tree);
            let z: Vec<f64> = q.iter().chain(&v).chain(&x).copied().collect();
            // RNEA at a = x.
            tree.rnea_derivatives(&q, &v, &x, &mut d);
            e_tau = e_tau.max(rel(d.tau(), tree.rnea(&q, &v, &x, &mut data)));
            let rnea_cols: Vec<Vec<f64>> = (0..2 * n)
                .map(|j| {
                    dual_column(&z, j, n, n, |q, v, a| {
                        dual.rnea(q, v, a, &mut dd).iter().map(|x| x.eps).collect()
                    })
                })
                .collect();
            e_rq = e_rq.max(rel_cols(d.dtau_dq(), &rnea_cols[..n]));
            e_rv = e_rv.max(rel_cols(d.dtau_dv(), &rnea_cols[n..]));
            // ABA at tau = x.
            tree.aba_derivatives(&q, &v, &x, &mut d).unwrap();
            let qdd = tree.aba(&q, &v, &x, &mut data).unwrap().to_vec();
            let aba_cols: Vec<Vec<f64>> = (0..3 * n)
                .map(|j| {
                    dual_column(&z, j, n, n, |q, v, t| {
                        let out = dual.aba(q, v, t, &mut dd).unwrap();
                        out.iter().map(|x| x.eps).collect()
                    })
                })
                .collect();
            // Both sides solve with M: rounding grows with its condition number κ.
            let eig = tree.mass_matrix(&q, &mut data).clone().symmetric_eigen();
            let kappa = eig.eigenvalues.max() / eig.eigenvalues.min();
            e_aq = e_aq.max(rel_cols(d.dqdd_dq(), &aba_cols[..n]) / kappa);
            e_av = e_av.max(rel_cols(d.dqdd_dv(), &aba_cols[n..2 * n]) / kappa);
            e_at = e_at.max(rel_cols(d.dqdd_dtau(), &aba_cols[2 * n..]) / kappa);
            e_qdd = e_qdd.max(rel(d.qdd(), &qdd) / kappa);
        }
    }
    eprintln!(
        "analytic vs dual: dtau/dq {e_rq:e}, dtau/dv {e_rv:e}; per unit of cond(M): \
         dqdd/dq {e_aq:e}, dqdd/dv {e_av:e}, dqdd/dtau {e_at:e}, qdd vs aba {e_qdd:e}; \
         tau {e_tau:e}"
    );
    assert!(e_tau < 1e-12 && e_rq < 1e-12 && e_rv < 1e-12);
    // 1e-14 κ: ~50 ε per unit of condition number.
    for e in [e_aq, e_av, e_at, e_qdd] {
        assert!(e < 1e-14, "{e:e}");
    }
}
