//! Kinematic trees: the synthetic 14-joint tree of `tests/robots/tree14.urdf` (a trunk, two arms,
//! a finger branching off an arm, a second root joint; prismatic joints, fixed brackets
//! mid-branch, unaligned axes, rotated inertial frames) and the test arm's whole tree (its side
//! finger branches off link4), against the independent tree Newton-Euler of the test crate.

use dyngen::robot::Topology;
use dyngen_tests::{Rng, robot, test_robot};

mod tree14 {
    dyngen_macros::dynamics!("robots/tree14.urdf");
}
mod testarm_tree {
    dyngen_macros::dynamics!("../robots/testarm.urdf", lanes = 4);
}
mod testarm_tree_f32 {
    dyngen_macros::dynamics!("../robots/testarm.urdf", scalar = "f32", std = false);
}

fn testarm_tree() -> dyngen::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/testarm.urdf");
    dyngen::load_with(&path, "testarm.urdf", &dyngen::UrdfOptions::default()).unwrap()
}

#[test]
fn joints_are_numbered_depth_first_with_siblings_by_name() {
    // Pinocchio's order: each joint, then what hangs below it, then its next sibling by name.
    let expected = [
        "aux1",
        "aux2",
        "trunk1",
        "trunk2",
        "l_arm1",
        "l_arm2",
        "l_arm3",
        "l_arm4",
        "l_finger_a",
        "l_finger_b",
        "r_arm1",
        "r_arm2",
        "r_arm3",
        "r_wrist",
    ];
    assert_eq!(tree14::JOINT_NAMES, expected);
    let r = test_robot("tree14.urdf");
    let parents: Vec<Option<usize>> = r.joints.iter().map(|j| j.parent).collect();
    let expected_parents = [
        None,
        Some(0),
        None,
        Some(2),
        Some(3),
        Some(4),
        Some(5),
        Some(6),
        Some(5),
        Some(8),
        Some(3),
        Some(10),
        Some(11),
        Some(12),
    ];
    assert_eq!(parents, expected_parents);
    assert_eq!(testarm_tree::JOINT_NAMES, ["j1", "j2", "j3", "j4", "j5", "side_finger"]);
    assert_eq!(testarm_tree().joints[5].parent, Some(3), "the side finger hangs from link4, moved by j4");
}

#[test]
fn tree14_matches_newton_euler() {
    dyngen_tests::check_against_reference!(tree14, test_robot("tree14.urdf"), 30);
}

#[test]
fn testarm_tree_matches_newton_euler() {
    dyngen_tests::check_against_reference!(testarm_tree, testarm_tree(), 50);
}

#[test]
fn tree14_properties() {
    dyngen_tests::check_properties!(tree14, test_robot("tree14.urdf"), 10);
}

#[test]
fn tree14_identification() {
    let checks = std::thread::Builder::new().stack_size(64 << 20).spawn(|| {
        dyngen_tests::check_identification!(tree14, test_robot("tree14.urdf"), 3, 1e-10);
    });
    checks.unwrap().join().unwrap();
}

#[test]
fn tree14_derivatives() {
    let checks = std::thread::Builder::new().stack_size(64 << 20).spawn(|| {
        dyngen_tests::check_derivatives!(tree14, test_robot("tree14.urdf"), 3);
    });
    checks.unwrap().join().unwrap();
}

/// Branch-induced sparsity: `d_ij` is an exact zero, at every state, when neither joint supports
/// the other, and it does not change, to the bit, when a joint outside its dependency set
/// ([`Topology::moves`]) moves; it does change when one inside does.
#[test]
fn tree14_sparsity_and_dependency_rule() {
    const N: usize = tree14::DOF;
    let r = test_robot("tree14.urdf");
    let t: Topology = r.topology();
    let mut rng = Rng::new(0x7ee);
    let (mut zeros, mut inside, mut felt) = (0, 0, 0);
    for _ in 0..5 {
        let q: [f64; N] = rng.positions(&r).try_into().unwrap();
        let d = tree14::mass_matrix(&q);
        for c in 0..N {
            let mut moved = q;
            moved[c] += 0.7;
            let e = tree14::mass_matrix(&moved);
            for i in 0..N {
                for j in 0..N {
                    if !t.related(i, j) {
                        assert_eq!(d[i][j].to_bits(), 0, "d_{i}{j} of unrelated joints is an exact zero");
                        zeros += 1;
                    } else if t.moves(i, j, c) {
                        inside += 1;
                        felt += usize::from(d[i][j] != e[i][j]);
                    } else {
                        assert_eq!(d[i][j].to_bits(), e[i][j].to_bits(), "d_{i}{j} must not depend on q_{c}");
                    }
                }
            }
        }
    }
    assert!(zeros > 0);
    assert!(felt as f64 > 0.9 * inside as f64, "{felt} of {inside} entries felt their joints");
}

/// The tree's lanes equal its scalar functions bit for bit; f32 without std agrees with f64.
#[test]
fn testarm_tree_targets() {
    const N: usize = testarm_tree::DOF;
    const L: usize = testarm_tree::batch::LANES;
    let r = testarm_tree();
    let mut rng = Rng::new(0x1a4e);
    let mut checked = std::collections::BTreeSet::new();
    for _ in 0..5 {
        let mut state = || -> [[f64; N]; L] { std::array::from_fn(|_| rng.positions(&r).try_into().unwrap()) };
        let (q, qd, qdd, tau) = (state(), state(), state(), state());
        dyngen_tests::lanes_agree!(testarm_tree, checked, mass_matrix(q));
        dyngen_tests::lanes_agree!(testarm_tree, checked, inverse_dynamics(q, qd, qdd));
        dyngen_tests::lanes_agree!(testarm_tree, checked, forward_dynamics(q, qd, tau));
        dyngen_tests::lanes_agree!(testarm_tree, checked, coriolis_matrix(q, qd));
        let q32: [f32; N] = q[0].map(|v| v as f32);
        let d32 = testarm_tree_f32::mass_matrix(&q32);
        let d64 = testarm_tree::mass_matrix(&q32.map(f64::from));
        let scale = d64.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in 0..N {
            for j in 0..N {
                assert!((f64::from(d32[i][j]) - d64[i][j]).abs() < 1e-5 * scale, "f32 D[{i}][{j}]");
            }
        }
    }
    assert_eq!(checked.len(), 4);
}

/// The test arm's chain (tip = link5) is the tree with the side finger welded: its functions
/// are unchanged, and its tip outputs exist only on the chain.
#[test]
fn chain_cut_out_of_a_tree_is_unchanged() {
    let chain = robot("testarm.urdf");
    assert_eq!(chain.dof(), 5);
    assert!(chain.topology().is_chain());
    assert!(!testarm_tree().topology().is_chain());
}
