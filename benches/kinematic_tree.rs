//! Speed of the kinematic-tree engine (the dynamics of every URDF FMU), next to a peer
//! measured in the same run: ns per ABA, RNEA and CRBA on ZORO-1 described as a tree
//! (modified DH rows as URDF joints) against the `SerialChain<6>` of ZORO-1 (DH
//! recursions with a compile-time joint count), and on branching trees (a dual-arm robot
//! with grippers on a fixed base, the same on a free-floating base). The f64 engine is
//! also timed through its dual-number instantiation, whose cost is what exact derivatives
//! would cost.
//!
//! `cargo bench --bench kinematic_tree`. Prints a table; asserts nothing about time.

use nalgebra::{Matrix3, SVector, Vector3};
use num_dual::Dual64;
use robofmu::dynamics::arms::{zoro1, zoro1_default};
use robofmu::dynamics::kinematic_tree::description::*;
use robofmu::dynamics::kinematic_tree::{rotation_rpy, KinematicTree, TreeData};
use robofmu::dynamics::rigid_body::{DhConvention, Frame, RigidBody};
use robofmu::dynamics::serial_chain::{ChainData, SerialChain};
use std::hint::black_box;
use std::time::Instant;

/// Median over `rounds` of the mean time per call of `f` in batches of `batch` calls (ns).
fn time_ns(rounds: usize, batch: usize, mut f: impl FnMut()) -> f64 {
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[rounds / 2]
}

/// xorshift: reproducible without a dependency; uniform in (−1, 1).
fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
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

fn pose(f: &Frame) -> Pose {
    Pose {
        xyz: f.pos.into(),
        rpy: rotation_rpy(&f.rot),
    }
}

fn joint(name: String, kind: JointKind, parent: usize, child: usize, origin: &Frame) -> Joint {
    Joint {
        name,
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

fn link(name: String, body: Option<&RigidBody>) -> Link {
    Link {
        name,
        inertial: body.and_then(inertial),
        visuals: vec![],
    }
}

/// Appends ZORO-1's six links and joints (modified DH: link i = DH frame i, axis z) under
/// link `parent`, mounted at `mount`; returns the index of the last link.
fn add_arm(
    chain: &SerialChain<6>,
    links: &mut Vec<Link>,
    joints: &mut Vec<Joint>,
    parent: usize,
    mount: Frame,
    tag: &str,
) -> usize {
    let mut prev = parent;
    for i in 0..6 {
        let mut origin = chain.joints()[i].transform(DhConvention::Modified, 0.0);
        if i == 0 {
            origin = mount * origin;
        }
        links.push(link(
            format!("{tag}link{}", i + 1),
            Some(&chain.bodies()[i]),
        ));
        joints.push(joint(
            format!("{tag}joint{}", i + 1),
            JointKind::Revolute,
            prev,
            links.len() - 1,
            &origin,
        ));
        prev = links.len() - 1;
    }
    prev
}

fn robot(root: RootJoint, links: Vec<Link>, joints: Vec<Joint>) -> RobotDescription {
    RobotDescription {
        format: FORMAT_VERSION,
        name: "bench".into(),
        root,
        root_link: 0,
        gravity: 9.80665,
        links,
        joints,
        frames: vec![],
        source: "benches/kinematic_tree.rs".into(),
    }
}

fn zoro_tree(chain: &SerialChain<6>) -> RobotDescription {
    let (mut links, mut joints) = (vec![link("base".into(), None)], vec![]);
    add_arm(chain, &mut links, &mut joints, 0, Frame::identity(), "");
    robot(RootJoint::Fixed, links, joints)
}

/// A torso joint carrying two ZORO-1 arms, each with a flange (fixed joint) and a
/// two-finger prismatic gripper: 1 + 2 × (6 + 2) = 17 joints.
fn dual_arm(chain: &SerialChain<6>, root: RootJoint) -> RobotDescription {
    let body = |m: f64, r: f64| {
        RigidBody::new(
            m,
            Vector3::new(0.0, 0.0, 0.02),
            Matrix3::identity() * (0.4 * m * r * r),
        )
        .unwrap()
    };
    let mut links = vec![
        link("base".into(), Some(&body(8.0, 0.2))),
        link("torso".into(), Some(&body(5.0, 0.15))),
    ];
    let mut joints = vec![joint(
        "torso_joint".into(),
        JointKind::Revolute,
        0,
        1,
        &Frame::translation(Vector3::new(0.0, 0.0, 0.4)),
    )];
    for (tag, y) in [("left_", 0.25f64), ("right_", -0.25)] {
        let turn = Frame::new(
            robofmu::dynamics::rigid_body::rot_x(y.signum() * -1.2),
            Vector3::new(0.0, y, 0.3),
        );
        let tip = add_arm(chain, &mut links, &mut joints, 1, turn, tag);
        links.push(link(format!("{tag}flange"), Some(&body(0.2, 0.03))));
        let flange = links.len() - 1;
        joints.push(joint(
            format!("{tag}flange_joint"),
            JointKind::Fixed,
            tip,
            flange,
            &Frame::translation(Vector3::new(0.0, 0.0, 0.05)),
        ));
        for (f, s) in [("a", 1.0), ("b", -1.0)] {
            links.push(link(format!("{tag}finger_{f}"), Some(&body(0.05, 0.01))));
            let mut j = joint(
                format!("{tag}finger_{f}_joint"),
                JointKind::Prismatic,
                flange,
                links.len() - 1,
                &Frame::translation(Vector3::new(0.0, 0.0, 0.04)),
            );
            j.axis = [0.0, s, 0.0];
            joints.push(j);
        }
    }
    robot(root, links, joints)
}

struct Row {
    aba: f64,
    rnea: f64,
    crba: f64,
}

fn time_tree(tree: &KinematicTree, states: usize) -> Row {
    let mut r = rng(0x9E37_79B9_7F4A_7C15);
    let xs: Vec<[Vec<f64>; 3]> = (0..states)
        .map(|_| {
            let mut q: Vec<f64> = (0..tree.nq()).map(|_| 3.0 * r()).collect();
            tree.normalize(&mut q);
            let v = (0..tree.nv()).map(|_| 3.0 * r()).collect();
            let t = (0..tree.nv()).map(|_| 3.0 * r()).collect();
            [q, v, t]
        })
        .collect();
    let mut data = TreeData::new(tree);
    let mut k = 0;
    let mut next = || {
        k += 1;
        &xs[k % states]
    };
    let aba = time_ns(31, 20_000, || {
        let [q, v, t] = next();
        black_box(
            tree.aba(black_box(q), black_box(v), black_box(t), &mut data)
                .ok(),
        );
    });
    let rnea = time_ns(31, 20_000, || {
        let [q, v, t] = next();
        black_box(tree.rnea(black_box(q), black_box(v), black_box(t), &mut data));
    });
    let crba = time_ns(31, 20_000, || {
        let [q, _, _] = next();
        black_box(tree.mass_matrix(black_box(q), &mut data));
    });
    Row { aba, rnea, crba }
}

fn time_dual_aba(tree: &KinematicTree) -> f64 {
    let dual = tree.cast::<Dual64>();
    let mut data = TreeData::new(&dual);
    let mut r = rng(7);
    let mut q: Vec<Dual64> = (0..dual.nq()).map(|_| Dual64::from(3.0 * r())).collect();
    dual.normalize(&mut q);
    let v: Vec<Dual64> = (0..dual.nv()).map(|_| Dual64::from(3.0 * r())).collect();
    let t: Vec<Dual64> = (0..dual.nv())
        .map(|i| Dual64::new(3.0 * r(), if i == 0 { 1.0 } else { 0.0 }))
        .collect();
    time_ns(31, 5_000, || {
        black_box(
            dual.aba(black_box(&q), black_box(&v), black_box(&t), &mut data)
                .ok(),
        );
    })
}

fn time_chain(chain: &SerialChain<6>) -> Row {
    let mut r = rng(0x9E37_79B9_7F4A_7C15);
    let xs: Vec<[SVector<f64, 6>; 3]> = (0..64)
        .map(|_| std::array::from_fn(|_| SVector::from_fn(|_, _| 3.0 * r())))
        .collect();
    let mut data = ChainData::new();
    let mut k = 0;
    let mut next = || {
        k += 1;
        &xs[k % 64]
    };
    let aba = time_ns(31, 20_000, || {
        let [q, v, t] = next();
        black_box(
            chain
                .aba(black_box(q), black_box(v), black_box(t), &mut data)
                .ok(),
        );
    });
    let rnea = time_ns(31, 20_000, || {
        let [q, v, t] = next();
        black_box(chain.rnea(black_box(q), black_box(v), black_box(t), &mut data));
    });
    let crba = time_ns(31, 20_000, || {
        let [q, _, _] = next();
        black_box(chain.mass_matrix(black_box(q), &mut data));
    });
    Row { aba, rnea, crba }
}

fn main() {
    let chain = zoro1(&zoro1_default()).unwrap();
    let zoro = KinematicTree::new(&zoro_tree(&chain)).unwrap();
    // The timed trees compute what the serial chain computes (a check, not a timing).
    let mut r = rng(3);
    let q = SVector::<f64, 6>::from_fn(|_, _| 3.0 * r());
    let v = SVector::<f64, 6>::from_fn(|_, _| 3.0 * r());
    let t = SVector::<f64, 6>::from_fn(|_, _| 3.0 * r());
    let a_chain = chain.aba(&q, &v, &t, &mut ChainData::new()).unwrap();
    let mut data = TreeData::new(&zoro);
    let a_tree = zoro
        .aba(q.as_slice(), v.as_slice(), t.as_slice(), &mut data)
        .unwrap();
    let diff = a_tree
        .iter()
        .zip(a_chain.iter())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        diff < 1e-10 * a_chain.amax().max(1.0),
        "tree and chain ABA differ by {diff:e}"
    );

    let peer = time_chain(&chain);
    println!(
        "{:<28} {:>4} {:>9} {:>9} {:>9}   {:>14}",
        "robot", "nv", "ABA ns", "RNEA ns", "CRBA ns", "ABA / chain ABA"
    );
    println!(
        "{:<28} {:>4} {:>9.1} {:>9.1} {:>9.1}   {:>14}",
        "ZORO-1 SerialChain<6>", 6, peer.aba, peer.rnea, peer.crba, "1.00"
    );
    let trees = [
        ("ZORO-1 as a tree", zoro.clone()),
        (
            "dual arm, fixed base",
            KinematicTree::new(&dual_arm(&chain, RootJoint::Fixed)).unwrap(),
        ),
        (
            "dual arm, free base",
            KinematicTree::new(&dual_arm(&chain, RootJoint::Free)).unwrap(),
        ),
    ];
    for (name, tree) in &trees {
        let row = time_tree(tree, 64);
        println!(
            "{:<28} {:>4} {:>9.1} {:>9.1} {:>9.1}   {:>14.2}",
            name,
            tree.nv(),
            row.aba,
            row.rnea,
            row.crba,
            row.aba / peer.aba
        );
    }
    let dual = time_dual_aba(&zoro);
    println!(
        "ZORO-1 tree ABA over Dual64: {dual:.1} ns ({:.1}× the f64 ABA of the chain)",
        dual / peer.aba
    );
}
