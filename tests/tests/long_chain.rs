//! The 36-joint synthetic chain (`tests/robots/chain36.urdf`): its module is about 600,000
//! lines, so it is built only with the `long-chain` feature and is an ignored test that
//! `.ci/run` runs on its own
//! (`cargo test -p dyngen-tests --features long-chain --test long_chain -- --ignored`).
//!
//! Unoptimised, its largest functions keep a stack slot for each of their ~250,000 values
//! (about 2 MB, the size of a test thread's stack), so the checks run on a thread with a
//! larger stack; optimised builds keep them in registers.

mod chain36 {
    // Without the derivatives: with them the module is 1.4 million lines (see the README).
    dyngen_macros::dynamics!("robots/chain36.urdf", snap_tolerance = 1e-9, derivatives = false);
}

#[test]
#[ignore = "a 600,000-line module: .ci/run runs it"]
fn chain36_matches_newton_euler() {
    use dyngen_tests::test_robot;
    let checks = std::thread::Builder::new().stack_size(512 << 20).spawn(|| {
        dyngen_tests::check_against_reference!(chain36, test_robot("chain36.urdf"), 5);
        dyngen_tests::check_properties!(chain36, test_robot("chain36.urdf"), 2);
    });
    checks.unwrap().join().unwrap();
}
