//! Long chains nobody tuned the generator for: the synthetic 12-joint chain of
//! `tests/robots/chain12.urdf` (unaligned axes everywhere, every third joint along no frame
//! axis, a prismatic joint every fifth, fixed brackets mid-chain, rotated inertial frames)
//! compiles in the test profile, with full debug info, and agrees with the reference.
//!
//! The 24- and 36-joint chains are the same suite behind the `long-chain` feature
//! (`chain24.rs`, `long_chain.rs`), which `.ci/run` turns on.

dyngen_tests::chain_suite!("robots/chain12.urdf", "chain12.urdf");
