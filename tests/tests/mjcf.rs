//! MJCF files against MuJoCo itself: dm_control's suite models (inertia from geoms, several
//! joints in one body, armature, damping, springs, includes, a free joint) and two files
//! written for the reader's every construct, each module held against `fixtures/mujoco.json`
//! (made by `fixtures/make_mujoco.py` with MuJoCo's constraints off, in dyngen's conventions):
//! M, C v + g, tau (damping and springs included), the forward dynamics, the kinetic and
//! potential energy, and every frame's pose and Jacobian, to 1e-9 relative.
//!
//! MuJoCo solves frictionloss as a constraint, which the fixture has off; dyngen's friction
//! has it as Coulomb friction, `frictionloss sign(qd)`, which the comparison takes off.

use dyngen_tests::{array, assert_close, fixture, numbers};

macro_rules! module {
    ($m:ident, $file:expr) => {
        mod $m {
            dyngen_macros::dynamics!($file, derivatives = false, identification = false);
        }
    };
}

module!(acrobot, "robots/dm_control/acrobot.xml");
module!(cartpole, "robots/dm_control/cartpole.xml");
module!(cheetah, "robots/dm_control/cheetah.xml");
module!(finger, "robots/dm_control/finger.xml");
module!(hopper, "robots/dm_control/hopper.xml");
module!(humanoid, "robots/dm_control/humanoid.xml");
module!(pendulum, "robots/dm_control/pendulum.xml");
module!(reacher, "robots/dm_control/reacher.xml");
module!(walker, "robots/dm_control/walker.xml");
module!(features, "robots/mjcf/features.xml");
module!(free_tree, "robots/mjcf/free_tree.xml");
module!(bounds, "robots/mjcf/bounds.xml");
module!(go2, "robots/menagerie/unitree_go2/go2.xml");
module!(h1, "robots/menagerie/unitree_h1/h1.xml");
module!(panda, "robots/menagerie/franka_emika_panda/panda.xml");

/// The module `$m` against MuJoCo's values for `$file`, at every state of the fixture.
macro_rules! against_mujoco {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            let data = fixture("mujoco.json");
            let robot = &data["robots"][$file];
            let names: Vec<&str> = robot["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
            assert_eq!($m::JOINT_NAMES.to_vec(), names, "{}: MuJoCo's joints in MuJoCo's order", $file);
            let states = robot["states"].as_array().unwrap();
            assert!(states.len() >= 3);
            for s in states {
                let q: [f64; $m::NQ] = array(&s["q"]);
                let (v, a, tau_in): ([f64; $m::DOF], [f64; $m::DOF], [f64; $m::DOF]) =
                    (array(&s["v"]), array(&s["a"]), array(&s["tau_in"]));
                let coulomb: [f64; $m::DOF] = array(&s["coulomb"]);
                let at = |what: &str| format!("{what} of {} at q = {q:?}", $file);
                let m: Vec<f64> = $m::mass_matrix(&q).iter().flatten().copied().collect();
                assert_close(&at("M"), &m, &numbers(&s["M"]), 1e-9);
                let (c, g) = ($m::coriolis(&q, &v), $m::gravity(&q));
                let h: Vec<f64> = c.iter().zip(&g).map(|(c, g)| c + g).collect();
                assert_close(&at("C v + g"), &h, &numbers(&s["h"]), 1e-9);
                let tau = $m::inverse_dynamics(&q, &v, &a);
                let tau: Vec<f64> = tau.iter().zip(&coulomb).map(|(t, c)| t - c).collect();
                assert_close(&at("tau"), &tau, &numbers(&s["tau"]), 1e-9);
                let with_coulomb: [f64; $m::DOF] = std::array::from_fn(|i| tau_in[i] + coulomb[i]);
                assert_close(&at("qdd"), &$m::forward_dynamics(&q, &v, &with_coulomb), &numbers(&s["qdd"]), 1e-8);
                let kinetic = $m::kinetic_energy(&q, &v);
                assert_close(&at("kinetic energy"), &[kinetic], &[s["kinetic"].as_f64().unwrap()], 1e-9);
                // Up to a constant: MuJoCo's counts the bodies welded to the world, dyngen's
                // the moving ones (zero at the base's origin).
                if let (Some(p), Some(p0)) = (s["potential"].as_f64(), states[0]["potential"].as_f64()) {
                    let q0: [f64; $m::NQ] = array(&states[0]["q"]);
                    let ours = $m::potential_energy(&q) - $m::potential_energy(&q0);
                    assert_close(&at("potential energy"), &[ours], &[p - p0], 1e-9);
                }
                let (poses, jacobians) = ($m::frame_poses(&q), $m::frame_jacobians(&q));
                assert!(!$m::FRAMES.is_empty(), "{}: frames by default", $file);
                for (f, name) in $m::FRAMES.iter().enumerate() {
                    // A site that shares its body's name is `site:NAME` in FRAMES.
                    let site =
                        &s["frames"][if name.starts_with("site:") { name.to_string() } else { format!("site:{name}") }];
                    let theirs = if site.is_null() { &s["frames"][format!("body:{name}")] } else { site };
                    assert!(!theirs.is_null(), "{}: frame {name} is MuJoCo's site or body", $file);
                    let pose: Vec<f64> = poses[f].iter().flatten().copied().collect();
                    assert_close(&at(&format!("pose of {name}")), &pose, &numbers(&theirs["pose"]), 1e-9);
                    let jac: Vec<f64> = jacobians[f].iter().flatten().copied().collect();
                    assert_close(&at(&format!("Jacobian of {name}")), &jac, &numbers(&theirs["jacobian"]), 1e-9);
                }
            }
        }
    };
}

against_mujoco!(acrobot_matches_mujoco, acrobot, "dm_control/acrobot.xml");
against_mujoco!(cartpole_matches_mujoco, cartpole, "dm_control/cartpole.xml");
against_mujoco!(cheetah_matches_mujoco, cheetah, "dm_control/cheetah.xml");
against_mujoco!(finger_matches_mujoco, finger, "dm_control/finger.xml");
against_mujoco!(hopper_matches_mujoco, hopper, "dm_control/hopper.xml");
against_mujoco!(humanoid_matches_mujoco, humanoid, "dm_control/humanoid.xml");
against_mujoco!(pendulum_matches_mujoco, pendulum, "dm_control/pendulum.xml");
against_mujoco!(reacher_matches_mujoco, reacher, "dm_control/reacher.xml");
against_mujoco!(walker_matches_mujoco, walker, "dm_control/walker.xml");
against_mujoco!(features_match_mujoco, features, "mjcf/features.xml");
against_mujoco!(free_tree_matches_mujoco, free_tree, "mjcf/free_tree.xml");
against_mujoco!(bounds_match_mujoco, bounds, "mjcf/bounds.xml");
against_mujoco!(go2_matches_mujoco, go2, "menagerie/unitree_go2/go2.xml");
against_mujoco!(h1_matches_mujoco, h1, "menagerie/unitree_h1/h1.xml");
// The fingers' <equality><joint> as a mimic coupling: MuJoCo's values mapped through it.
against_mujoco!(panda_matches_mujoco, panda, "menagerie/franka_emika_panda/panda.xml");
