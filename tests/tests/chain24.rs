//! The 24-joint synthetic chain (`tests/robots/chain24.urdf`, built like the 12-joint one of
//! `chains.rs`): its two modules are 900,000 lines and take minutes and gigabytes to build in the
//! test profile, so they are built only with the `long-chain` feature, which `.ci/run` turns on
//! (`cargo test -p dyngen-tests --features long-chain --test chain24`).

dyngen_tests::chain_suite!("robots/chain24.urdf", "chain24.urdf");
