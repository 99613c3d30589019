//! The URDF robots against Pinocchio 4.1: M, G, C qd, tau, qdd, both energies, the tip
//! frame's pose and its Jacobian, the joint torque regressor, and tau and M with a payload on the
//! last body, from the committed fixture `tests/fixtures/pinocchio.json` (made by
//! `make_pinocchio_fixture.py`).
//! Relative error <= 1e-10. Pinocchio's tau has no friction, so ours is compared less b(qd).

use crate::robots::{panda, testarm, ur5};
use dyngen_tests::rel_err;

const TOL: f64 = 1e-10;
const FLOOR: f64 = 1e-3;
/// The derivatives' bound (issue #13: 1e-9 relative).
const DERIVATIVE_TOL: f64 = 1e-9;

fn fixture() -> serde_json::Value {
    dyngen_tests::fixture("pinocchio.json")
}

use dyngen_tests::numbers as vec;

macro_rules! against_pinocchio {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            const N: usize = $m::DOF;
            let data = fixture();
            let robot = &data["robots"][$file];
            let names: Vec<&str> = robot["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
            assert_eq!(names, $m::JOINT_NAMES.to_vec(), "same joints in the same order");
            let states = robot["states"].as_array().unwrap();
            assert!(states.len() >= 20);
            let arr = |v: &serde_json::Value| -> [f64; N] { vec(v).try_into().unwrap() };
            let payload = &robot["payload"];
            let com: [f64; 3] = vec(&payload["com"]).try_into().unwrap();
            let rows: Vec<[f64; 3]> =
                payload["inertia"].as_array().unwrap().iter().map(|r| vec(r).try_into().unwrap()).collect();
            let inertia: [[f64; 3]; 3] = rows.try_into().unwrap();
            let loaded = $m::add_payload(&$m::PARAMS, payload["mass"].as_f64().unwrap(), &com, &inertia);
            for s in states {
                let (q, v, a) = (arr(&s["q"]), arr(&s["v"]), arr(&s["a"]));
                let m: Vec<f64> = s["M"].as_array().unwrap().iter().flat_map(vec).collect();
                let ours: Vec<f64> = $m::mass_matrix(&q).iter().flatten().copied().collect();
                assert!(rel_err(&ours, &m, FLOOR) < TOL, "M at {q:?}: {} {ours:?} {m:?}", rel_err(&ours, &m, FLOOR));
                assert!(rel_err(&$m::gravity(&q), &vec(&s["G"]), FLOOR) < TOL, "G at {q:?}");
                assert!(rel_err(&$m::coriolis(&q, &v), &vec(&s["Cv"]), FLOOR) < TOL, "C qd at {q:?}");
                let b = $m::friction(&v);
                let tau: Vec<f64> = $m::inverse_dynamics(&q, &v, &a).iter().zip(&b).map(|(t, b)| t - b).collect();
                assert!(rel_err(&tau, &vec(&s["tau"]), FLOOR) < TOL, "tau at {q:?}");
                // Pinocchio's aba has no friction: hand ours the torque plus b(qd).
                let tau_in = arr(&s["tau_in"]);
                let with_b: [f64; N] = std::array::from_fn(|i| tau_in[i] + b[i]);
                assert!(rel_err(&$m::forward_dynamics(&q, &v, &with_b), &vec(&s["aba"]), FLOOR) < TOL, "qdd at {q:?}");
                let k = s["kinetic"].as_f64().unwrap();
                assert!(rel_err(&[$m::kinetic_energy(&q, &v)], &[k], FLOOR) < TOL, "K at {q:?}");
                let p = s["potential"].as_f64().unwrap();
                assert!(rel_err(&[$m::potential_energy(&q)], &[p], FLOOR) < TOL, "P at {q:?}");
                // The tip frame (`tip` in the fixture) and its Jacobian, LOCAL_WORLD_ALIGNED.
                let pose: Vec<f64> = s["pose"].as_array().unwrap().iter().flat_map(vec).collect();
                let ours: Vec<f64> = $m::end_effector_pose(&q).iter().flatten().copied().collect();
                assert!(rel_err(&ours, &pose, FLOOR) < TOL, "pose at {q:?}: {ours:?} vs {pose:?}");
                let jac: Vec<f64> = s["jacobian"].as_array().unwrap().iter().flat_map(vec).collect();
                let ours: Vec<f64> = $m::jacobian(&q).iter().flatten().copied().collect();
                assert!(rel_err(&ours, &jac, FLOOR) < TOL, "jacobian at {q:?}: {ours:?} vs {jac:?}");
                // The regressor's body columns are Pinocchio's, in its order.
                let reg: Vec<f64> = s["regressor"].as_array().unwrap().iter().flat_map(vec).collect();
                let ours: Vec<f64> = $m::regressor(&q, &v, &a).iter().flat_map(|row| row[..10 * N].to_vec()).collect();
                assert!(rel_err(&ours, &reg, FLOOR) < TOL, "regressor at {q:?}: {}", rel_err(&ours, &reg, FLOOR));
                // With the payload, at run time: tau (less friction) and M.
                let b = $m::friction(&v);
                let tau: Vec<f64> =
                    $m::inverse_dynamics_with(&loaded, &q, &v, &a).iter().zip(&b).map(|(t, b)| t - b).collect();
                assert!(rel_err(&tau, &vec(&s["tau_payload"]), FLOOR) < TOL, "tau with the payload at {q:?}");
                let m: Vec<f64> = s["M_payload"].as_array().unwrap().iter().flat_map(vec).collect();
                let ours: Vec<f64> = $m::mass_matrix_with(&loaded, &q).iter().flatten().copied().collect();
                assert!(rel_err(&ours, &m, FLOOR) < TOL, "M with the payload at {q:?}");
                // The derivatives. Pinocchio's have no friction: dtau/dqd gains the viscous
                // diagonal fv (in PARAMS), and with tau_in + b(qd) handed to ours, dqdd/dqd is
                // Pinocchio's less M^-1 diag(fv).
                let mat = |key: &str| -> Vec<f64> { s[key].as_array().unwrap().iter().flat_map(vec).collect() };
                let fv: [f64; N] = std::array::from_fn(|i| $m::PARAMS[10 * N + 4 * i + 1]);
                let (dq, dqd) = $m::inverse_dynamics_derivatives(&q, &v, &a);
                let flat = |m: &[[f64; N]; N]| -> Vec<f64> { m.iter().flatten().copied().collect() };
                assert!(rel_err(&flat(&dq), &mat("dtau_dq"), FLOOR) < DERIVATIVE_TOL, "dtau/dq at {q:?}");
                let theirs: Vec<f64> = mat("dtau_dv")
                    .iter()
                    .enumerate()
                    .map(|(k, x)| if k / N == k % N { x + fv[k % N] } else { *x })
                    .collect();
                assert!(rel_err(&flat(&dqd), &theirs, FLOOR) < DERIVATIVE_TOL, "dtau/dqd at {q:?}");
                let minv = mat("Minv");
                assert!(rel_err(&flat(&$m::mass_matrix_inverse(&q)), &minv, FLOOR) < DERIVATIVE_TOL, "M^-1 at {q:?}");
                let (aq, aqd, atau) = $m::forward_dynamics_derivatives(&q, &v, &with_b);
                assert!(rel_err(&flat(&aq), &mat("daba_dq"), FLOOR) < DERIVATIVE_TOL, "dqdd/dq at {q:?}");
                let theirs: Vec<f64> =
                    mat("daba_dv").iter().enumerate().map(|(k, x)| x - minv[k] * fv[k % N]).collect();
                assert!(rel_err(&flat(&aqd), &theirs, FLOOR) < DERIVATIVE_TOL, "dqdd/dqd at {q:?}");
                assert!(rel_err(&flat(&atau), &minv, FLOOR) < DERIVATIVE_TOL, "dqdd/dtau at {q:?}");
                // An external wrench on the tip: Pinocchio's rnea and aba with fext.
                let w: [f64; 6] = vec(&s["wrench"]).try_into().unwrap();
                let tau: Vec<f64> =
                    $m::inverse_dynamics_external(&q, &v, &a, &w).iter().zip(&b).map(|(t, b)| t - b).collect();
                assert!(rel_err(&tau, &vec(&s["tau_fext"]), FLOOR) < TOL, "tau with fext at {q:?}");
                let qdd = $m::forward_dynamics_external(&q, &v, &with_b, &w);
                assert!(rel_err(&qdd, &vec(&s["aba_fext"]), FLOOR) < TOL, "qdd with fext at {q:?}");
                // And tau - J^T w from the module's own Jacobian; with w = 0 the plain functions.
                let jac = $m::jacobian(&q);
                let plain = $m::inverse_dynamics(&q, &v, &a);
                let by_jacobian: Vec<f64> =
                    (0..N).map(|j| plain[j] - (0..6).map(|r| jac[r][j] * w[r]).sum::<f64>()).collect();
                assert!(rel_err(&$m::inverse_dynamics_external(&q, &v, &a, &w), &by_jacobian, FLOOR) < TOL);
                assert_eq!($m::inverse_dynamics_external(&q, &v, &a, &[0.0; 6]), plain);
            }
        }
    };
}

against_pinocchio!(ur5_matches_pinocchio, ur5, "ur5.urdf");
against_pinocchio!(panda_matches_pinocchio, panda, "panda.urdf");
against_pinocchio!(testarm_matches_pinocchio, testarm, "testarm.urdf");

mod ur5_motors {
    dyngen_macros::dynamics!("robots/ur5_motors.toml");
}

/// A TOML file that takes the UR5 from its URDF and attaches motors by joint name: the same
/// rigid-body model, plus N^2 J_m on the diagonal and the motors' friction.
#[test]
fn urdf_based_toml_adds_actuators_by_name() {
    let data = fixture();
    for s in data["robots"]["ur5.urdf"]["states"].as_array().unwrap() {
        let q: [f64; 6] = vec(&s["q"]).try_into().unwrap();
        let v: [f64; 6] = vec(&s["v"]).try_into().unwrap();
        let (plain, motors) = (ur5::mass_matrix(&q), ur5_motors::mass_matrix(&q));
        for i in 0..6 {
            for j in 0..6 {
                let extra = match (i, j) {
                    (1, 1) => 101.0 * 101.0 * 4e-5,
                    (5, 5) => 51.0 * 51.0 * 1e-5,
                    _ => 0.0,
                };
                assert!((motors[i][j] - plain[i][j] - extra).abs() < 1e-12, "D{i}{j}");
            }
        }
        let b = ur5_motors::friction(&v);
        let expect =
            [0.0, 101.0 * 101.0 * 1e-4 * v[1] + 101.0 * 0.05 * v[1].signum(), 0.0, 0.0, 0.0, 51.0 * 51.0 * 2e-5 * v[5]];
        for i in 0..6 {
            assert!((b[i] - expect[i]).abs() < 1e-12, "b{i}: {} vs {}", b[i], expect[i]);
        }
    }
    assert_eq!(ur5_motors::JOINT_NAMES, ur5::JOINT_NAMES);
}

#[test]
fn urdf_based_toml_names_unknown_joints() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let text = std::fs::read_to_string(dir.join("ur5_motors.toml")).unwrap().replace("wrist_3_joint", "wrist3_joint");
    let e = dyngen::parse_in(&text, "ur5_motors.toml", &dir, &Default::default()).unwrap_err().to_string();
    assert!(e.contains("joint `wrist3_joint` is not a movable joint of the chain"), "{e}");
    assert!(e.contains("did you mean `wrist_3_joint`?"), "{e}");
    let line = text.lines().position(|l| l.contains("wrist3_joint")).unwrap() + 1;
    assert!(e.starts_with(&format!("ur5_motors.toml:{line}:8: error")), "{e}");
    let e =
        dyngen::parse_in(&text.replace("urdf = ", "dh = \"standard\"\nurdf = "), "x.toml", &dir, &Default::default())
            .unwrap_err()
            .to_string();
    assert!(e.contains("unknown field `dh`"), "{e}");
}
