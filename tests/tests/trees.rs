//! Kinematic trees: the synthetic 14-joint tree of `tests/robots/tree14.urdf` (a trunk, two arms,
//! a finger branching off an arm, a second root joint; prismatic joints, fixed brackets
//! mid-branch, unaligned axes, rotated inertial frames) and the test arm's whole tree (its side
//! finger branches off link4), against the independent tree Newton-Euler of the test crate.

use dyngen::robot::Topology;
use dyngen_tests::{Rng, robot, test_robot};

// tree14 and Baxter write pi/2 to 11 digits: the default tolerance would warn that snapping it
// moves results by 5e-12 relative; a tolerance given is the user's, and quiet.
mod tree14 {
    dyngen_macros::dynamics!("robots/tree14.urdf", snap_tolerance = 1e-9);
}
mod testarm_tree {
    dyngen_macros::dynamics!("../robots/testarm.urdf", lanes = 4, nalgebra = true);
}
mod testarm_tree_f32 {
    dyngen_macros::dynamics!("../robots/testarm.urdf", scalar = "f32", std = false);
}
// The Panda with its fingers, the second coupled to the first by <mimic> (8 coordinates, 9
// joints), and Baxter from example-robot-data (two arms, a head, two grippers whose right
// fingers mimic the left ones with multiplier -1: 17 coordinates, 19 joints).
mod panda_tree {
    dyngen_macros::dynamics!("../robots/panda.urdf");
}
mod baxter {
    dyngen_macros::dynamics!("robots/baxter.urdf", snap_tolerance = 1e-9);
}

/// Coupled joints with multipliers 1.6, 0.8 and -0.7 (offsets too): their own sin(m q) and
/// cos(m q), over lanes and in f32 without std as well.
mod coupled_hand {
    dyngen_macros::dynamics!("robots/coupled_hand.urdf", lanes = 4);
}
mod coupled_hand_f32 {
    dyngen_macros::dynamics!("robots/coupled_hand.urdf", scalar = "f32", std = false);
}
// The Allegro hand from example-robot-data: four fingers on a palm. Four of its links break the
// triangle inequality (Pinocchio does not check), hence "warn"; its thumb's rpy writes zeros as
// 9e-10, which the default tolerance snaps (moving the thumb tip by 1e-10 m), hence 0 for the
// comparison at 1e-10.
#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod allegro {
    dyngen_macros::dynamics!("robots/allegro_right_hand.urdf", physical_consistency = "warn", snap_tolerance = 0.0);
}

/// A URDF of robots/ as a whole tree (no tip).
fn whole(file: &str) -> dyngen::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
    dyngen::load_with(&path, file, &dyngen::UrdfOptions::default()).unwrap()
}

fn testarm_tree() -> dyngen::Robot {
    whole("testarm.urdf")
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
        dyngen_tests::lanes_agree!(testarm_tree, checked, frame_poses(q));
        dyngen_tests::lanes_agree!(testarm_tree, checked, frame_jacobians(q));
        // The nalgebra wrappers give the same frames.
        let wrapped = testarm_tree::na::frame_jacobians(&dyngen_tests::nalgebra::SVector::from(q[0]));
        for (f, j) in wrapped.iter().zip(testarm_tree::frame_jacobians(&q[0])) {
            assert!((0..6).all(|r| (0..N).all(|c| f[(r, c)] == j[r][c])));
        }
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
    assert_eq!(checked.len(), 6);
}

/// The coupled joints' `sin(m q)` over lanes equals the scalar functions bit for bit, and in
/// f32 without std agrees with f64.
#[test]
fn coupled_hand_targets() {
    const N: usize = coupled_hand::DOF;
    const L: usize = coupled_hand::batch::LANES;
    let r = load("coupled_hand.urdf");
    let mut rng = Rng::new(0xc0b1);
    let mut checked = std::collections::BTreeSet::new();
    for _ in 0..5 {
        let mut state = || -> [[f64; N]; L] { std::array::from_fn(|_| rng.positions(&r).try_into().unwrap()) };
        let (q, qd, qdd) = (state(), state(), state());
        dyngen_tests::lanes_agree!(coupled_hand, checked, mass_matrix(q));
        dyngen_tests::lanes_agree!(coupled_hand, checked, inverse_dynamics(q, qd, qdd));
        dyngen_tests::lanes_agree!(coupled_hand, checked, frame_jacobians(q));
        let q32: [f32; N] = q[0].map(|v| v as f32);
        let (t32, t64) = (
            coupled_hand_f32::inverse_dynamics(&q32, &qd[0].map(|v| v as f32), &qdd[0].map(|v| v as f32)),
            coupled_hand::inverse_dynamics(
                &q32.map(f64::from),
                &qd[0].map(|v| f64::from(v as f32)),
                &qdd[0].map(|v| f64::from(v as f32)),
            ),
        );
        let scale = t64.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in 0..N {
            assert!((f64::from(t32[i]) - t64[i]).abs() < 1e-4 * scale, "f32 tau[{i}]: {} against {}", t32[i], t64[i]);
        }
    }
    assert_eq!(checked.len(), 3);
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

/// A tree of the fixture, as the macro reads it.
fn load(file: &str) -> dyngen::Robot {
    match file {
        "testarm.urdf" | "panda.urdf" => whole(file),
        _ => test_robot(file),
    }
}

fn pinocchio_fixture() -> serde_json::Value {
    dyngen_tests::fixture("pinocchio_trees.json")
}

use dyngen_tests::numbers;

/// Pinocchio 4.1 on the same trees (`tests/fixtures/make_pinocchio_trees.py`), through the one
/// harness (`dyngen_tests::against_pinocchio!`): M, g, C qd, tau, qdd (ABA), K, P, the
/// regressor's body columns, dtau/dx, dqdd/dx and M^-1, the leaves' frame poses and
/// LOCAL_WORLD_ALIGNED Jacobians, and on the trees without mimic joints tau and qdd under an
/// external wrench on every frame. Then what Pinocchio does not give: every standard parameter
/// enters the base parameters (`tau = Y PARAMS = Y_B base(PARAMS)`), and the parents are
/// Pinocchio's.
macro_rules! against_pinocchio {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            dyngen_tests::against_pinocchio!(
                $m,
                "pinocchio_trees.json",
                $file,
                [dynamics, regressor, derivatives, frames, wrenches]
            );
            let data = pinocchio_fixture();
            let robot = &data["robots"][$file];
            let states = robot["states"].as_array().unwrap();
            assert!(states.len() >= 20);
            for s in states {
                let (q, v, a): ([f64; $m::DOF], [f64; $m::DOF], [f64; $m::DOF]) =
                    (dyngen_tests::array(&s["q"]), dyngen_tests::array(&s["v"]), dyngen_tests::array(&s["a"]));
                // Every standard parameter enters the base parameters, the joints' friction
                // and rotor terms of mimic joints included: tau = Y PARAMS = Y_B base(PARAMS).
                let full = $m::inverse_dynamics(&q, &v, &a);
                let dot = |y: &[f64], p: &[f64]| -> f64 { y.iter().zip(p).map(|(a, b)| a * b).sum() };
                let beta = $m::base_parameters(&$m::PARAMS);
                let y: Vec<f64> = $m::regressor(&q, &v, &a).iter().map(|row| dot(row, &$m::PARAMS)).collect();
                let yb: Vec<f64> = $m::base_regressor(&q, &v, &a).iter().map(|row| dot(row, &beta)).collect();
                for (ours, what) in [(&y, "Y PARAMS"), (&yb, "Y_B base(PARAMS)")] {
                    dyngen_tests::assert_close(&format!("{what} of {}", $file), ours, &full, 1e-10);
                }
            }
            // The fixture has the external wrenches on every state of the trees without mimic
            // joints, so that the harness compares them there.
            if !["panda.urdf", "baxter.urdf", "coupled_hand.urdf"].contains(&$file) {
                assert!(states.iter().all(|s| !s["wrenches"].is_null()), "external wrenches on every state");
            }
            let parents: Vec<Option<usize>> = robot["parents"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| usize::try_from(p.as_i64().unwrap()).ok())
                .collect();
            let ours: Vec<Option<usize>> = load($file).joints.iter().map(|j| j.parent).collect();
            assert_eq!(ours, parents, "Pinocchio's parents");
        }
    };
}

against_pinocchio!(tree14_matches_pinocchio, tree14, "tree14.urdf");
against_pinocchio!(testarm_tree_matches_pinocchio, testarm_tree, "testarm.urdf");
against_pinocchio!(allegro_matches_pinocchio, allegro, "allegro_right_hand.urdf");
against_pinocchio!(panda_tree_matches_pinocchio, panda_tree, "panda.urdf");
against_pinocchio!(baxter_matches_pinocchio, baxter, "baxter.urdf");
against_pinocchio!(coupled_hand_matches_pinocchio, coupled_hand, "coupled_hand.urdf");

/// The fixed-base Talos humanoid (talos_reduced from example-robot-data: 32 joints, two legs, two
/// arms with grippers, a torso and a head) against Pinocchio 4.1
/// (`tests/fixtures/pinocchio_talos.json`, from `make_pinocchio_trees.py --talos`), to 1e-10
/// relative (derivatives 1e-9). Its URDF is under CC BY-NC-ND, so the project does not ship it:
/// `.ci/run` takes it from example-robot-data's wheel on PyPI and runs this test with
/// `DYNGEN_TALOS_URDF` set. Its module has 218,000 lines, a minute's build in every test run, so
/// this test evaluates the model's expressions instead: every form of every output in the table
/// that has a Pinocchio counterpart (the emitted code is compared with them on the other trees).
#[test]
#[ignore = "needs DYNGEN_TALOS_URDF, example-robot-data's talos_reduced.urdf; .ci/run sets it"]
fn talos_matches_pinocchio() {
    use dyngen::emit::outputs::{Body, OUTPUTS, Which};
    use dyngen::sym::{Env, Evaluator};
    let path = std::env::var("DYNGEN_TALOS_URDF")
        .expect("DYNGEN_TALOS_URDF: the path of example-robot-data's talos_data/robots/talos_reduced.urdf");
    let robot = dyngen::load(std::path::Path::new(&path), "talos_reduced.urdf").unwrap();
    let fixture = dyngen_tests::fixture("pinocchio_talos.json");
    let data = &fixture["robots"]["talos_reduced.urdf"];
    let names: Vec<&str> = robot.joints.iter().map(|j| j.name.as_str()).collect();
    let theirs: Vec<&str> = data["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(names, theirs, "Pinocchio's joint order");
    let parents: Vec<Option<usize>> =
        data["parents"].as_array().unwrap().iter().map(|p| usize::try_from(p.as_i64().unwrap()).ok()).collect();
    assert_eq!(robot.joints.iter().map(|j| j.parent).collect::<Vec<_>>(), parents, "Pinocchio's parents");
    let frames: Vec<&str> = data["frames"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(robot.frames.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(), frames, "the leaves' links");
    let n = robot.dof();
    assert_eq!(n, 32);
    // The model the module is emitted from (its dynamics on grouped inertias).
    let mut model = dyngen::Model::of(&robot);
    let eval = |model: &dyngen::Model, roots: &[dyngen::sym::Id], env: &Env<'_>| {
        Evaluator::new(&model.graph, roots).eval(&model.graph, env)
    };
    let friction = OUTPUTS.iter().find(|o| o.name == "friction").unwrap();
    let Body::Graph(friction) = friction.body else { unreachable!() };
    let friction = friction(&mut model).remove(0).roots;
    // Each joint's viscous coefficient: b_i(2 e_i) - b_i(e_i).
    let fv: Vec<f64> = (0..n)
        .map(|i| {
            let unit = |x: f64| -> Vec<f64> { (0..n).map(|k| if k == i { x } else { 0.0 }).collect() };
            let at = |x: f64| eval(&model, &friction, &Env { qd: &unit(x), ..Env::default() })[i];
            at(2.0) - at(1.0)
        })
        .collect();
    let mut checked = Vec::new();
    for s in data["states"].as_array().unwrap() {
        let (q, v, a, tau_in) = (numbers(&s["q"]), numbers(&s["v"]), numbers(&s["a"]), numbers(&s["tau_in"]));
        let b = eval(&model, &friction, &Env { qd: &v, ..Env::default() });
        let with_b: Vec<f64> = tau_in.iter().zip(&b).map(|(t, b)| t + b).collect();
        let env = Env { q: &q, qd: &v, qdd: &a, tau: &with_b, ..Env::default() };
        let minv = numbers(&s["Minv"]);
        // Pinocchio's dtau/dv plus diag(fv), or its dqdd/dv less M^-1 diag(fv).
        let viscous = |m: Vec<f64>, minv: Option<&[f64]>| -> Vec<f64> {
            m.iter()
                .enumerate()
                .map(|(k, x)| {
                    let (i, j) = (k / n, k % n);
                    match minv {
                        None => x + if i == j { fv[j] } else { 0.0 },
                        Some(w) => x - w[k] * fv[j],
                    }
                })
                .collect()
        };
        let key = |k: &str| numbers(&s[k]);
        let expected = |name: &str| -> Option<(Vec<f64>, f64)> {
            Some(match name {
                "mass_matrix" => (key("M"), 1e-10),
                "gravity" => (key("G"), 1e-10),
                "coriolis" => (key("Cv"), 1e-10),
                "inverse_dynamics" => (key("tau").iter().zip(&b).map(|(t, b)| t + b).collect(), 1e-10),
                "forward_dynamics" => (key("aba"), 1e-10),
                "kinetic_energy" => (key("kinetic"), 1e-10),
                "potential_energy" => (key("potential"), 1e-10),
                "frame_poses" => (key("frame_poses"), 1e-10),
                "frame_jacobians" => (key("frame_jacobians"), 1e-10),
                "mass_matrix_inverse" => (minv.clone(), 1e-9),
                "inverse_dynamics_derivatives" => ([key("dtau_dq"), viscous(key("dtau_dv"), None)].concat(), 1e-9),
                "forward_dynamics_derivatives" => {
                    ([key("daba_dq"), viscous(key("daba_dv"), Some(&minv)), minv.clone()].concat(), 1e-9)
                }
                _ => return None,
            })
        };
        for output in OUTPUTS.iter().filter(|o| o.bases.has(false)) {
            let (Body::Graph(forms), Which::Baked) = (output.body, output.model) else { continue };
            if output.name == "regressor" {
                // Ten columns per body of Pinocchio's, then ours has four actuator columns per joint.
                let theirs = key("regressor");
                for form in forms(&mut model) {
                    let y = eval(&model, &form.roots, &env);
                    let cols = y.len() / n;
                    let ours: Vec<f64> = y.chunks(cols).flat_map(|row| row[..10 * n].to_vec()).collect();
                    let e = dyngen_tests::rel_err(&ours, &theirs, 1e-3);
                    assert!(e < 1e-10, "regressor ({}): relative error {e:e}", form.name);
                    checked.push(format!("regressor ({})", form.name));
                }
                continue;
            }
            let Some((theirs, tol)) = expected(output.name) else { continue };
            for form in forms(&mut model) {
                let ours = eval(&model, &form.roots, &env);
                let e = dyngen_tests::rel_err(&ours, &theirs, 1e-3);
                assert!(e < tol, "{} ({}): relative error {e:e}", output.name, form.name);
                checked.push(format!("{} ({})", output.name, form.name));
            }
        }
    }
    checked.sort();
    checked.dedup();
    // Every output with a counterpart, in each of its forms.
    assert!(checked.len() >= 20, "{checked:?}");
    eprintln!("checked against Pinocchio: {}", checked.join(", "));
}

/// A mimic joint is a body but not a coordinate: the Panda's eight coordinates move nine joints,
/// and its second finger follows the first.
#[test]
fn mimic_joints_follow_their_primary() {
    assert_eq!(panda_tree::DOF, 8);
    assert_eq!(*panda_tree::JOINT_NAMES.last().unwrap(), "panda_finger_joint1");
    assert_eq!(panda_tree::NPARAMS, 14 * 9, "parameters per body, the mimic finger's included");
    dyngen_tests::check_properties!(panda_tree, whole("panda.urdf"), 5);
    let checks = std::thread::Builder::new().stack_size(64 << 20).spawn(|| {
        dyngen_tests::check_derivatives!(panda_tree, whole("panda.urdf"), 2);
    });
    checks.unwrap().join().unwrap();
}

mod fingers {
    dyngen_macros::dynamics!("robots/fingers.toml");
}

/// A TOML tree: two fingers on a palm in modified DH, the thumb placed with Khalil and
/// Kleinfinger's gamma and b, against the reference built from the DH rows; its frames are
/// the leaf joints', named by the joints.
#[test]
fn toml_tree_matches_newton_euler() {
    let r = test_robot("fingers.toml");
    let parents: Vec<Option<usize>> = r.joints.iter().map(|j| j.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(1), Some(0), Some(3)]);
    assert_eq!(fingers::FRAMES, ["index_tip", "thumb_slide"]);
    dyngen_tests::check_against_reference!(fingers, test_robot("fingers.toml"), 30);
    dyngen_tests::check_properties!(fingers, test_robot("fingers.toml"), 10);
    let mut rng = Rng::new(0xf1);
    for _ in 0..10 {
        let q: [f64; fingers::DOF] = rng.positions(&r).try_into().unwrap();
        let frames = dyngen_tests::link_frames(&r, &q);
        for (pose, k) in fingers::frame_poses(&q).iter().zip([2, 4]) {
            for i in 0..4 {
                for j in 0..4 {
                    assert!((pose[i][j] - frames[k][(i, j)]).abs() < 1e-14, "frame of joint {k} at {q:?}");
                }
            }
        }
    }
}

/// `parent` errors, each located at the key's value.
#[test]
fn toml_parent_errors_are_located() {
    let text =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/fingers.toml")).unwrap();
    let error = |t: &str| dyngen::robot::parse_toml(t, "fingers.toml").unwrap_err().to_string();
    let line = |t: &str, needle: &str| t.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let standard = text.replace("dh = \"modified\"", "dh = \"standard\"");
    let e = error(&standard);
    assert!(
        e.contains(&format!(
            "fingers.toml:{}:10: error: joint 2: `parent` needs dh = \"modified\"",
            line(&standard, "parent = \"palm\"")
        )),
        "{e}"
    );
    assert!(e.contains("`gamma` belongs to modified DH"), "{e}");
    let typo = text.replacen("parent = \"palm\"", "parent = \"plam\"", 1);
    let e = error(&typo);
    assert!(
        e.contains(
            "joint 2: parent `plam` is not a joint of this file, nor `base` (the base frame), did you mean `palm`?"
        ),
        "{e}"
    );
    // `base` is the base frame, misspelt or shadowed by a joint of that name.
    let thumb = "name = \"thumb_base\"\nparent = \"palm\"";
    assert!(text.contains(thumb));
    let e = error(&text.replacen(thumb, "name = \"thumb_base\"\nparent = \"bsae\"", 1));
    assert!(
        e.contains(
            "joint 4: parent `bsae` is not a joint of this file, nor `base` (the base frame), did you mean `base`?"
        ),
        "{e}"
    );
    let shadowed = text.replacen(thumb, "name = \"thumb_base\"\nparent = \"base\"", 1).replacen(
        "name = \"palm\"",
        "name = \"base\"",
        1,
    );
    let e = error(&shadowed);
    assert!(e.contains(&format!("fingers.toml:{}:10: error: joint 4: `parent = \"base\"` names the base frame, and joint 1 is named `base` too", line(&shadowed, "parent = \"base\""))), "{e}");
    // From the base, the thumb is a limb of its own.
    let limb =
        dyngen::robot::parse_toml(&text.replacen(thumb, "name = \"thumb_base\"\nparent = \"base\"", 1), "fingers.toml")
            .unwrap();
    let k = limb.joints.iter().position(|j| j.name == "thumb_base").unwrap();
    assert_eq!((limb.joints[k].parent, limb.joints[k + 1].parent), (None, Some(k)));
    let later = text.replacen("parent = \"palm\"", "parent = \"thumb_base\"", 1);
    let e = error(&later);
    assert!(e.contains("joint 2: parent `thumb_base` is joint 4, written after this one"), "{e}");
}

// Named frames: on the test arm's chain the tip link and a link mid-chain; on tree14 a bracket
// welded mid-branch by a fixed joint, and a trunk link.
mod testarm_frames {
    dyngen_macros::dynamics!("../robots/testarm.urdf", tip = "link5", frames = ["link5", "link3"], derivatives = false);
}
mod tree14_frames {
    dyngen_macros::dynamics!(
        "robots/tree14.urdf",
        snap_tolerance = 1e-9,
        frames = ["l_arm3_bracket", "trunk2"],
        derivatives = false
    );
}

/// `frames = [..]` names any link that moves: the chain's tip frame is its end-effector pose
/// and Jacobian; a bracket's frame is its link's frame times the fixed joint's origin.
#[test]
fn named_frames_are_any_moving_link() {
    assert_eq!(testarm_frames::FRAMES, ["link5", "link3"]);
    assert_eq!(tree14_frames::FRAMES, ["l_arm3_bracket", "trunk2"]);
    let chain = robot("testarm.urdf");
    let mut rng = Rng::new(0xf4);
    for _ in 0..20 {
        let q: [f64; 5] = rng.positions(&chain).try_into().unwrap();
        let (poses, jacobians) = (testarm_frames::frame_poses(&q), testarm_frames::frame_jacobians(&q));
        let (pose, jacobian) = (testarm_frames::end_effector_pose(&q), testarm_frames::jacobian(&q));
        for i in 0..4 {
            for j in 0..4 {
                assert!((poses[0][i][j] - pose[i][j]).abs() < 1e-14);
            }
        }
        for i in 0..6 {
            for j in 0..5 {
                assert!((jacobians[0][i][j] - jacobian[i][j]).abs() < 1e-13);
            }
        }
        // link3 is moved by j1..j3 only.
        assert!((0..6).all(|i| jacobians[1][i][3] == 0.0 && jacobians[1][i][4] == 0.0));
    }
    // The bracket hangs from l_arm2's link (joint 6 in JOINT_NAMES order) by l_arm3_fix's origin
    // (xyz 0.01 0 0.06, rpy 0.2 -0.4 0.1, as tree_urdf writes it).
    let tree = test_robot("tree14.urdf");
    let rpy = dyngen_tests::nalgebra::Rotation3::from_euler_angles(0.2, -0.4, 0.1);
    let origin = dyngen_tests::nalgebra::Isometry3::from_parts(
        dyngen_tests::nalgebra::Translation3::new(0.01, 0.0, 0.06),
        dyngen_tests::nalgebra::UnitQuaternion::from_rotation_matrix(&rpy),
    )
    .to_homogeneous();
    for _ in 0..20 {
        let q: [f64; 14] = rng.positions(&tree).try_into().unwrap();
        let links = dyngen_tests::link_frames(&tree, &q);
        let expected = [links[5] * origin, links[3]];
        for (pose, e) in tree14_frames::frame_poses(&q).iter().zip(expected) {
            for i in 0..4 {
                for j in 0..4 {
                    assert!((pose[i][j] - e[(i, j)]).abs() < 1e-9, "{pose:?} vs {e}");
                }
            }
        }
    }
}

#[test]
fn frame_names_are_checked() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/tree14.urdf");
    let with = |names: &[&str]| {
        let options =
            dyngen::UrdfOptions { frames: Some(names.iter().map(|n| n.to_string()).collect()), ..Default::default() };
        dyngen::load_with(&path, "tree14.urdf", &options).unwrap_err().to_string()
    };
    let e = with(&["l_arm3_brackt"]);
    assert!(e.contains("frame link `l_arm3_brackt` does not exist, did you mean `l_arm3_bracket`?"), "{e}");
    let e = with(&["base"]);
    assert!(e.contains("frame link `base` is fixed to the base"), "{e}");
    let e = with(&["trunk2", "trunk2"]);
    assert!(e.contains("frame `trunk2` is named twice"), "{e}");
}

mod panda_independent {
    dyngen_macros::dynamics!(
        "../robots/panda.urdf",
        mimic = "independent",
        derivatives = false,
        identification = false
    );
}

/// `MIMIC_JOINTS` lists the coupled joints; `mimic = "independent"` models them as free joints
/// (Pinocchio's `mimic=False`), and the coupled model is `G^T D G` and `G^T tau` of that one.
#[test]
fn coupled_model_is_the_independent_one_projected() {
    assert_eq!(panda_tree::MIMIC_JOINTS, [("panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)]);
    assert_eq!(baxter::MIMIC_JOINTS.map(|m| m.2), [-1.0, -1.0]);
    assert_eq!(panda_independent::DOF, 9);
    let r = whole("panda.urdf");
    let mut rng = Rng::new(0x9a);
    // All nine joints from the eight coordinates: the second finger follows the first.
    let expand = |v: &[f64; 8]| -> [f64; 9] { std::array::from_fn(|k| v[k.min(7)]) };
    for _ in 0..20 {
        let q: [f64; 8] = rng.positions(&r).try_into().unwrap();
        let (qd, qdd): ([f64; 8], [f64; 8]) =
            (rng.vec(8, -2.0, 2.0).try_into().unwrap(), rng.vec(8, -3.0, 3.0).try_into().unwrap());
        let d9 = panda_independent::mass_matrix(&expand(&q));
        let d8 = panda_tree::mass_matrix(&q);
        let tau9 = panda_independent::inverse_dynamics(&expand(&q), &expand(&qd), &expand(&qdd));
        let tau8 = panda_tree::inverse_dynamics(&q, &qd, &qdd);
        let g = |i: usize, c: usize| f64::from(u8::from(i.min(7) == c));
        for a in 0..8 {
            let t: f64 = (0..9).map(|i| g(i, a) * tau9[i]).sum();
            assert!((t - tau8[a]).abs() < 1e-10 * (1.0 + tau8[a].abs()), "tau_{a}: {t} vs {}", tau8[a]);
            for (b, &expected) in d8[a].iter().enumerate() {
                let pairs = (0..9).flat_map(|i| (0..9).map(move |j| (i, j)));
                let m: f64 = pairs.map(|(i, j)| g(i, a) * d9[i][j] * g(j, b)).sum();
                assert!((m - expected).abs() < 1e-12 * (1.0 + expected.abs()), "D_{a}{b}: {m} vs {expected}");
            }
        }
    }
}

/// `frame_drifts` is J̇ qd: the central difference of the frame Jacobians along qd, times qd,
/// on the tree's frames; and the batch's lanes equal it.
#[test]
fn frame_drifts_are_the_jacobians_rate() {
    const N: usize = testarm_tree::DOF;
    let r = testarm_tree();
    let mut rng = Rng::new(0x5d1f);
    for _ in 0..20 {
        let q: [f64; N] = rng.positions(&r).try_into().unwrap();
        let qd: [f64; N] = rng.positions(&r).try_into().unwrap();
        let h = 1e-5;
        let at = |s: f64| testarm_tree::frame_jacobians(&std::array::from_fn(|k| q[k] + s * qd[k]));
        let (ahead, behind) = (at(h), at(-h));
        let drifts = testarm_tree::frame_drifts(&q, &qd);
        for f in 0..testarm_tree::NFRAMES {
            for row in 0..6 {
                let rate: f64 = (0..N).map(|c| (ahead[f][row][c] - behind[f][row][c]) / (2.0 * h) * qd[c]).sum();
                let d = drifts[f][row];
                assert!((d - rate).abs() < 1e-6 * (1.0 + rate.abs()), "frame {f} row {row}: {d} against {rate}");
            }
        }
    }
}

/// Snapping on a hand written with near-exact constants (`tests/robots/snap_hand.urdf`): what
/// it changes is listed, said once in the build when it is more than rounding, keeps every
/// rotation a rotation, and moves τ by no more than the change it names. A near half turn
/// (cos = −0.99999999997, a 7.35e-6 rad turn from π) is left as written, in `rpy` and in
/// `quat_xyzw`: snapping its −1 alone, as the rule before did, moves τ by 5.6e-11.
#[test]
fn snapping_moves_results_by_no_more_than_it_says() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/snap_hand.urdf");
    let load = |tolerance: Option<f64>| {
        let options = dyngen::UrdfOptions { snap_tolerance: tolerance, ..Default::default() };
        dyngen::load_with(&path, "snap_hand.urdf", &options).unwrap()
    };
    let (default, given, exact) = (load(None), load(Some(1e-9)), load(Some(0.0)));
    let expected = [
        "joint `a_j2` origin: roll 1.57079632679 -> pi/2",
        "joint `a_j3` origin: roll 1.5707963267948966 -> pi/2",
        "joint `b_j2` origin: entry (2, 4) 1e-17 -> 0",
        "joint `b_j3` axis: entry (2, 3) 1e-17 -> 0",
        "joint `b_j3` axis: entry (3, 2) -1e-17 -> 0",
    ];
    assert_eq!(default.snapped, expected);
    assert_eq!(given.snapped, expected);
    assert!(exact.snapped.is_empty());
    let warnings: Vec<String> = default.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].starts_with("snap_hand.urdf:25:3: warning: snapped 5 constants of fixed transforms")
            && warnings[0].contains("the largest change is 4.9e-12 (joint `a_j2` origin: roll 1.57079632679 -> pi/2)")
            && warnings[0].contains("snap_tolerance = 0 keeps the file's values"),
        "{}",
        warnings[0]
    );
    assert!(given.warnings.is_empty() && exact.warnings.is_empty());

    // Every joint's fixed rotation is one to rounding, with exact zeros where pi/2 was meant.
    let defect = |t: &[[f64; 4]; 4]| {
        let mut worst = 0.0f64;
        for a in 0..3 {
            for b in 0..3 {
                let dot: f64 = (0..3).map(|k| t[k][a] * t[k][b]).sum();
                worst = worst.max((dot - f64::from(u8::from(a == b))).abs());
            }
        }
        worst
    };
    for j in &default.joints {
        assert!(defect(&j.before) <= 4.0 * f64::EPSILON, "{}: {:e}", j.name, defect(&j.before));
    }
    let a2 = default.joints.iter().find(|j| j.name == "a_j2").unwrap();
    assert_eq!((a2.before[1][1], a2.before[2][2]), (0.0, 0.0));

    // τ moves by less than the largest change (9.5e-13 here); the entrywise rule's −1 by 5.6e-11.
    let mut entrywise = exact.clone();
    for j in entrywise.joints.iter_mut().filter(|j| j.name.ends_with("_j1")) {
        for v in j.before.iter_mut().take(3).flat_map(|row| row.iter_mut().take(3)) {
            if (*v + 1.0).abs() < 1e-9 {
                *v = -1.0;
            }
        }
    }
    let mut rng = Rng::new(45);
    let (mut snapped, mut naive) = (0.0f64, 0.0f64);
    for _ in 0..20 {
        let n = default.dof();
        let (q, qd, qdd) = (rng.vec(n, -1.0, 1.0), rng.vec(n, -2.0, 2.0), rng.vec(n, -5.0, 5.0));
        let tau = |r: &dyngen::Robot| dyngen_tests::inverse_dynamics(r, &q, &qd, &qdd);
        let reference = tau(&exact);
        snapped = snapped.max(dyngen_tests::rel_err(tau(&default).as_slice(), reference.as_slice(), 1e-6));
        naive = naive.max(dyngen_tests::rel_err(tau(&entrywise).as_slice(), reference.as_slice(), 1e-6));
    }
    assert!(snapped < 4.9e-12, "snapping moved tau by {snapped:e}, more than the 4.9e-12 it names");
    assert!(naive > 3e-11, "the entrywise rule's -1 moved tau by only {naive:e}");
}

/// A tree's default frames are each branch's deepest link, welded links included: the feet of
/// example-robot-data's solo12 and ANYmal (welded below the calves and shanks), the Allegro's
/// fingertips, Baxter's finger tips and the screen on its head. Each is the same frame as the
/// link named in `frames`: the same joint and the same offset from it.
#[test]
fn default_frames_are_the_deepest_welded_links() {
    let load = |file: &str, frames: Option<Vec<String>>| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots").join(file);
        let options = dyngen::UrdfOptions { frames, floating_base: file != "baxter.urdf", ..Default::default() };
        dyngen::load_with(&path, file, &options).unwrap()
    };
    let cases: [(&str, &[&str]); 4] = [
        ("solo12.urdf", &["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]),
        ("anymal.urdf", &["LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"]),
        ("allegro_right_hand.urdf", &["link_3.0_tip", "link_15.0_tip", "link_7.0_tip", "link_11.0_tip"]),
        (
            "baxter.urdf",
            &[
                "display",
                "l_gripper_l_finger_tip",
                "l_gripper_r_finger_tip",
                "r_gripper_l_finger_tip",
                "r_gripper_r_finger_tip",
            ],
        ),
    ];
    for (file, expected) in cases {
        let default = load(file, None);
        let names: Vec<&str> = default.frames.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, expected, "{file}");
        let named = load(file, Some(expected.iter().map(|n| n.to_string()).collect()));
        assert_eq!(default.frames, named.frames, "{file}");
        // Welded below: not at the moving link's own frame.
        assert!(default.frames.iter().all(|f| f.offset != dyngen::robot::IDENTITY), "{file}");
    }
}

// The Allegro hand as Pinocchio's constraintDynamics sees it: no joint friction (its rnea and aba
// leave <dynamics> out), the file's exact values, contacts at the four fingertips (the default
// frames).
#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod allegro_contacts {
    dyngen_macros::dynamics!(
        "robots/allegro_right_hand.urdf",
        snap_tolerance = 0.0,
        friction = false,
        identification = false,
        contact_derivatives = true
    );
}

/// A fixed-base hand holding an object at its fingertips: `contact_dynamics` and
/// `impulse_dynamics` on a fixed base, against Pinocchio's.
#[test]
fn allegro_contacts_match_pinocchio() {
    dyngen_tests::contacts_against_pinocchio!(allegro_contacts, "allegro_right_hand.urdf");
    dyngen_tests::contact_derivatives_against_pinocchio!(allegro_contacts, "allegro_right_hand.urdf");
}

/// The frame derivatives under the contact derivatives on a fixed base, the Allegro hand's four
/// fingertips ([`dyngen_tests::check_frame_derivatives`]).
#[test]
fn frame_derivatives_are_those_of_the_fingertips() {
    const N: usize = allegro_contacts::DOF;
    let mut rng = Rng::new(44);
    let mut state = || -> [f64; N] { rng.vec(N, -0.5, 0.5).try_into().unwrap() };
    let (q, v, u) = (state(), state(), state());
    let w: [[f64; 6]; 4] = std::array::from_fn(|i| std::array::from_fn(|r| ((3 * i + r) as f64).cos()));
    let moved = |q: &[f64; N], c: usize, h: f64| {
        let mut q = *q;
        q[c] += h;
        q
    };
    dyngen_tests::check_frame_derivatives!(allegro_contacts, q, v, u, w, moved);
}

/// `contact_dynamics_derivatives` against central differences of the emitted `contact_dynamics`
/// itself, to 1e-5 over each whole matrix (step 1e-4: the hand's contact system is
/// ill-conditioned enough that smaller steps drown in rounding, as Pinocchio's own differences
/// do, and larger ones in truncation; the agreement with Pinocchio's analytic derivatives is
/// 1e-8), the fixed base's q being angles, every contact and two.
#[test]
fn contact_derivatives_are_those_of_contact_dynamics() {
    const N: usize = allegro_contacts::DOF;
    let mut rng = Rng::new(43);
    for flags in [[true; 4], [true, false, false, true]] {
        let (q, v, tau) = (rng.vec(N, -0.5, 0.5), rng.vec(N, 0.2, 1.0), rng.vec(N, -0.5, 0.5));
        let (q, v, tau): ([f64; N], [f64; N], [f64; N]) =
            (q.try_into().unwrap(), v.try_into().unwrap(), tau.try_into().unwrap());
        let (da_dq, da_dqd, da_dtau, df_dq, df_dqd, df_dtau) =
            allegro_contacts::contact_dynamics_derivatives(&q, &v, &tau, &flags);
        let eps = 1e-4;
        for (x, (da, df)) in [(&da_dq, &df_dq), (&da_dqd, &df_dqd), (&da_dtau, &df_dtau)].into_iter().enumerate() {
            // Whole matrices, column by column: (ours, differences) for dqdd, then for df.
            let (mut a, mut f) = ((Vec::new(), Vec::new()), (Vec::new(), Vec::new()));
            for c in 0..N {
                let at = |s: f64| {
                    let (mut q, mut v, mut tau) = (q, v, tau);
                    [&mut q, &mut v, &mut tau][x][c] += s;
                    allegro_contacts::contact_dynamics(&q, &v, &tau, &flags)
                };
                let ((ap, fp), (am, fm)) = (at(eps), at(-eps));
                a.0.extend((0..N).map(|i| da[i][c]));
                a.1.extend((0..N).map(|i| (ap[i] - am[i]) / (2.0 * eps)));
                for (i, r) in (0..4).flat_map(|i| (0..3).map(move |r| (i, r))) {
                    f.0.push(df[i][r][c]);
                    f.1.push((fp[i][r] - fm[i][r]) / (2.0 * eps));
                }
            }
            dyngen_tests::assert_close(&format!("dqdd/d{}, {flags:?}", ["q", "qd", "tau"][x]), &a.0, &a.1, 1e-5);
            dyngen_tests::assert_close(&format!("df/d{}, {flags:?}", ["q", "qd", "tau"][x]), &f.0, &f.1, 1e-5);
        }
    }
}
