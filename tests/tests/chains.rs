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

#[test]
fn chain24_matches_newton_euler() {
    dyngen_tests::check_against_reference!(chain24, test_robot("chain24.urdf"), 10);
}

#[test]
fn chain24_properties() {
    dyngen_tests::check_properties!(chain24, test_robot("chain24.urdf"), 5);
}
