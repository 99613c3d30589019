//! The URDF robots against Pinocchio 4.1: M, G, C qd, tau, qdd, both energies, the tip
//! frame's pose and its Jacobian, the joint torque regressor, and tau and M with a payload on the
//! last body, from the committed fixture `tests/fixtures/pinocchio.json` (made by
//! `make_pinocchio_fixture.py`).
//! Relative error <= 1e-10. Pinocchio's tau has no friction, so ours is compared less b(qd).

use crate::robots::{panda, testarm, ur5};
use dyngen_tests::numbers as vec;

fn fixture() -> serde_json::Value {
    dyngen_tests::fixture("pinocchio.json")
}

/// The chains through the one harness (`dyngen_tests::against_pinocchio!`): the dynamics, the
/// tip's pose, Jacobian and external wrench, the regressor, the payload and the derivatives.
macro_rules! chain_against_pinocchio {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            dyngen_tests::against_pinocchio!(
                $m,
                "pinocchio.json",
                $file,
                [dynamics, tip, regressor, payload, derivatives]
            );
            assert!(fixture()["robots"][$file]["states"].as_array().unwrap().len() >= 20);
        }
    };
}

chain_against_pinocchio!(ur5_matches_pinocchio, ur5, "ur5.urdf");
chain_against_pinocchio!(panda_matches_pinocchio, panda, "panda.urdf");
chain_against_pinocchio!(testarm_matches_pinocchio, testarm, "testarm.urdf");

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
