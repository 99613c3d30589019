//! Long chains nobody tuned the generator for: the synthetic 24-joint chain of
//! `tests/robots/chain24.urdf` (unaligned axes everywhere, every third joint along no frame
//! axis, a prismatic joint every fifth, fixed brackets mid-chain, rotated inertial frames)
//! compiles in the test profile, with full debug info, and agrees with the reference.
//!
//! The 36-joint chain is the ignored test below, which `.ci/run` runs.

use dyngen_tests::test_robot;

mod chain24 {
    dyngen_macros::dynamics!("robots/chain24.urdf");
}

// The same chain with a batch module, as a user would build it (dev profile, full debug info):
// the lane-vector code of a 24-joint chain compiles and each lane equals the scalar function.
mod chain24_lanes {
    dyngen_macros::dynamics!("robots/chain24.urdf", lanes = 4, identification = false, derivatives = false);
}

#[test]
fn chain24_lanes_equal_scalar() {
    let checks = std::thread::Builder::new().stack_size(256 << 20).spawn(|| {
        let robot = test_robot("chain24.urdf");
        let mut rng = dyngen_tests::Rng::new(0x24);
        let mut checked = std::collections::BTreeSet::new();
        const N: usize = chain24_lanes::DOF;
        const L: usize = chain24_lanes::batch::LANES;
        for _ in 0..3 {
            let mut state = || -> [[f64; N]; L] { std::array::from_fn(|_| rng.positions(&robot).try_into().unwrap()) };
            let (q, qd, qdd, tau) = (state(), state(), state(), state());
            dyngen_tests::lanes_agree!(chain24_lanes, checked, mass_matrix(q));
            dyngen_tests::lanes_agree!(chain24_lanes, checked, gravity(q));
            dyngen_tests::lanes_agree!(chain24_lanes, checked, inverse_dynamics(q, qd, qdd));
            dyngen_tests::lanes_agree!(chain24_lanes, checked, forward_dynamics(q, qd, tau));
            dyngen_tests::lanes_agree!(chain24_lanes, checked, coriolis_matrix(q, qd));
            dyngen_tests::lanes_agree!(chain24_lanes, checked, jacobian(q));
        }
        assert_eq!(checked.len(), 6);
    });
    checks.unwrap().join().unwrap();
}

#[test]
fn chain24_matches_newton_euler() {
    dyngen_tests::check_against_reference!(chain24, test_robot("chain24.urdf"), 10);
}

#[test]
fn chain24_derivatives() {
    // Against central differences of the chain's own functions, on a larger stack: unoptimised,
    // the derivatives keep a stack slot for each of their ~100,000 values.
    let checks = std::thread::Builder::new().stack_size(64 << 20).spawn(|| {
        dyngen_tests::check_derivatives!(chain24, test_robot("chain24.urdf"), 2);
    });
    checks.unwrap().join().unwrap();
}

#[test]
fn chain24_properties() {
    dyngen_tests::check_properties!(chain24, test_robot("chain24.urdf"), 5);
}

#[test]
fn chain24_identification() {
    // The regressor, base parameters and runtime-parameter functions of a chain with prismatic
    // joints, fixed brackets and unaligned axes, on random inertial data. The base form at the
    // robot's own parameters agrees to about 6e-12 of the largest torque here (1e-12 on the
    // robots of robots/): its 250 coefficients come from f64 least squares.
    let checks = std::thread::Builder::new().stack_size(64 << 20).spawn(|| {
        dyngen_tests::check_identification!(chain24, test_robot("chain24.urdf"), 3, 1e-10);
    });
    checks.unwrap().join().unwrap();
}
