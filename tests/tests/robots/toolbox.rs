//! The DH robots' kinematics against the Robotics Toolbox for Python: `end_effector_pose` is
//! `fkine` and `jacobian` is `jacob0`, from the committed fixture `tests/fixtures/rtb.json`
//! (made by `make_rtb_fixture.py`). Relative error <= 1e-10.

use crate::robots::{puma560, stanford};
use dyngen_tests::{FLOOR, TOL, rel_err};

fn fixture() -> serde_json::Value {
    dyngen_tests::fixture("rtb.json")
}

use dyngen_tests::numbers as flat;

macro_rules! against_toolbox {
    ($test:ident, $m:ident, $file:expr) => {
        #[test]
        fn $test() {
            let data = fixture();
            let states = data["robots"][$file]["states"].as_array().unwrap();
            assert!(states.len() >= 20);
            for s in states {
                let q: [f64; $m::DOF] = flat(&s["q"]).try_into().unwrap();
                let pose: Vec<f64> = $m::end_effector_pose(&q).iter().flatten().copied().collect();
                assert!(rel_err(&pose, &flat(&s["fkine"]), FLOOR) < TOL, "fkine at {q:?}: {pose:?}");
                let jac: Vec<f64> = $m::jacobian(&q).iter().flatten().copied().collect();
                assert!(rel_err(&jac, &flat(&s["jacob0"]), FLOOR) < TOL, "jacob0 at {q:?}: {jac:?}");
            }
        }
    };
}

against_toolbox!(puma560_matches_the_toolbox, puma560, "puma560.toml");
against_toolbox!(stanford_matches_the_toolbox, stanford, "stanford.toml");
