//! The other targets (#14): f32 modules, `batch` modules over lanes of states, and their
//! combinations with `std = false`, against the plain f64 functions.

use std::collections::BTreeSet;

use dyngen_tests::{check_against_reference, check_lanes, f32_errors, robot};

/// Groups of states per batch check.
const GROUPS: usize = 24;
/// States per f32 error measurement.
const STATES: usize = 2000;

/// The functions a chain's module has (the identification and motor ones when present).
fn table(identification: bool, motors: bool) -> BTreeSet<&'static str> {
    use dyngen::emit::outputs::Needs;
    dyngen::emit::OUTPUTS
        .iter()
        .filter(|o| o.bases.has(false))
        .filter(|o| match o.needs {
            Needs::Always => true,
            Needs::Identification => identification,
            Needs::Motors => motors,
            Needs::Derivatives | Needs::Inverse | Needs::Chain | Needs::Tip => true,
            Needs::Frames | Needs::Floating | Needs::Contacts | Needs::FrameDerivatives | Needs::Springs => false,
        })
        .map(|o| o.name)
        .collect()
}

/// Runs `f` on a thread with a 64 MB stack: unoptimised, the batch derivatives of a 7-joint arm
/// keep thousands of lane vectors on the stack (see the README's limits).
fn big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new().stack_size(64 << 20).spawn(f).unwrap().join().unwrap();
}

macro_rules! batch_robot {
    ($(#[$attr:meta])* $test:ident, $m:ident, $file:expr, motors: $motors:tt, $($option:tt)*) => {
        #[allow(deprecated)] // the PUMA and Stanford files relax their consistency checks
        $(#[$attr])*
        mod $m {
            dyngen_macros::dynamics!($($option)*);
        }
        #[test]
        fn $test() {
            big_stack(|| {
                let checked = check_lanes!($m, f64, robot($file), GROUPS, identification: true, motors: $motors);
                assert_eq!(checked, table(true, $motors), "every function of the table is checked");
            });
        }
    };
}

// `lanes = 4` on every robot in robots/: each lane of each batch function equals the scalar
// function on that lane's state, bit for bit.
batch_robot!(pendulum_lanes_equal_scalar, pendulum4, "pendulum.toml", motors: false, "../robots/pendulum.toml", lanes = 4);
batch_robot!(planar2_lanes_equal_scalar, planar2_4, "planar2.toml", motors: false, "../robots/planar2.toml", lanes = 4);
batch_robot!(puma560_lanes_equal_scalar, puma560_4, "puma560.toml", motors: true, "../robots/puma560.toml", lanes = 4);
batch_robot!(stanford_lanes_equal_scalar, stanford4, "stanford.toml", motors: false, "../robots/stanford.toml", lanes = 4);
batch_robot!(ur5_lanes_equal_scalar, ur5_4, "ur5.urdf", motors: false, "../robots/ur5.urdf", lanes = 4);
batch_robot!(panda_lanes_equal_scalar, panda4, "panda.urdf", motors: false, "../robots/panda.urdf", tip = "panda_hand", lanes = 4);
batch_robot!(testarm_lanes_equal_scalar, testarm4, "testarm.urdf", motors: false, "../robots/testarm.urdf", tip = "link5", lanes = 4);
// Eight f64 lanes: one AVX-512 vector, or without AVX-512 (this default build) the body twice
// over four lanes, each lane in its place.
batch_robot!(puma560_lanes8_equal_scalar, puma560_8, "puma560.toml", motors: true, "../robots/puma560.toml", lanes = 8);
// Without `unsafe` (`mirror_lanes = false`): the lane vector stays an array whatever the
// target, and the bodies store into a zeroed result through references; `forbid` fails the
// build on any `unsafe`, or any `allow(unsafe_code)`, in the module.
batch_robot!(#[forbid(unsafe_code)] stanford_safe_lanes8_equal_scalar, stanford_safe8, "stanford.toml", motors: false, "../robots/stanford.toml", lanes = 8, mirror_lanes = false);

#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma560_f32 {
    dyngen_macros::dynamics!("../robots/puma560.toml", scalar = "f32");
}
mod ur5_f32 {
    dyngen_macros::dynamics!("../robots/ur5.urdf", snap_tolerance = 1e-9, scalar = "f32");
}
mod panda_f32 {
    dyngen_macros::dynamics!("../robots/panda.urdf", tip = "panda_hand", scalar = "f32");
}

/// The bound on f32 outputs: relative to each output's largest entry, over random states.
const F32_BOUND: f64 = 1e-5;

/// Asserts the f32 errors `[D, G, tau, qdd]` within [`F32_BOUND`], and prints them.
fn assert_f32(name: &str, errors: [f64; 4]) {
    eprintln!(
        "{name}: f32 vs f64, worst relative error D {:.1e}, G {:.1e}, tau {:.1e}, qdd {:.1e}",
        errors[0], errors[1], errors[2], errors[3]
    );
    for (output, e) in ["D", "G", "tau", "qdd"].iter().zip(errors) {
        assert!(e <= F32_BOUND, "{name}: {output} in f32 is {e:e} from f64 (bound {F32_BOUND:e})");
        assert!(e > 0.0, "{name}: {output} was compared");
    }
}

#[test]
fn f32_modules_agree_with_f64() {
    assert_f32("puma560", f32_errors!(puma560_f32, puma560_4, robot("puma560.toml"), STATES));
    assert_f32("ur5", f32_errors!(ur5_f32, ur5_4, robot("ur5.urdf"), STATES));
    assert_f32("panda", f32_errors!(panda_f32, panda4, robot("panda.urdf"), STATES));
}

/// f32 constants are the model's f64 values rounded once: PARAMS entry by entry.
#[test]
fn f32_constants_are_rounded_once() {
    for (a, b) in panda_f32::PARAMS.iter().zip(panda4::PARAMS) {
        assert_eq!(*a, b as f32);
    }
}

/// An f32 integrator step against the f64 one.
#[test]
fn f32_integrators_agree_with_f64() {
    let q = [0.3f32, -0.7, 1.1, 0.2, -0.4, 0.9];
    let qd = [0.5f32, 0.1, -0.3, 0.8, -0.2, 0.4];
    let tau = [2.0f32, -10.0, 5.0, 0.1, -0.2, 0.05];
    let w = |x: [f32; 6]| x.map(f64::from);
    let (a, b) = (ur5_f32::rk4_step(&q, &qd, &tau, 1e-3), ur5_4::rk4_step(&w(q), &w(qd), &w(tau), 1e-3));
    let (c, d) = (
        ur5_f32::semi_implicit_euler_step(&q, &qd, &tau, 1e-3),
        ur5_4::semi_implicit_euler_step(&w(q), &w(qd), &w(tau), 1e-3),
    );
    for (x, y) in [(a.0, b.0), (a.1, b.1), (c.0, d.0), (c.1, d.1)] {
        for (u, v) in x.iter().zip(y) {
            assert!((f64::from(*u) - v).abs() <= 1e-5 * v.abs().max(1.0), "{u} vs {v}");
        }
    }
}

// The combinations: `std = false, scalar = "f32"`; `scalar = "f32", lanes = 8` (`lanes = 4`
// is above, on every robot).
#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma560_core_f32 {
    dyngen_macros::dynamics!("../robots/puma560.toml", std = false, scalar = "f32");
}
mod ur5_f32_8 {
    dyngen_macros::dynamics!("../robots/ur5.urdf", snap_tolerance = 1e-9, scalar = "f32", lanes = 8);
}
// Written over several lines, as rustfmt formats a long invocation: CI's clippy run checks that
// the expansion raises no lint there (the tokens carry the path literal's one-line span).
mod panda_core_f32_8 {
    dyngen_macros::dynamics!(
        "../robots/panda.urdf",
        tip = "panda_hand",
        std = false,
        scalar = "f32",
        lanes = 8,
        identification = false
    );
}

#[test]
fn core_f32_agrees_with_f64() {
    assert_f32("puma560 core f32", f32_errors!(puma560_core_f32, puma560_4, robot("puma560.toml"), STATES));
}

#[test]
fn f32_batches_equal_their_scalar_functions_and_agree_with_f64() {
    big_stack(f32_batches);
}

fn f32_batches() {
    let checked = check_lanes!(ur5_f32_8, f32, robot("ur5.urdf"), GROUPS, identification: true, motors: false);
    assert_eq!(checked, table(true, false));
    assert_f32("ur5 f32 lanes 8", f32_errors!(ur5_f32_8, ur5_4, robot("ur5.urdf"), STATES));
    // The embedded-SIMD case: core only, f32, eight lanes.
    let checked =
        check_lanes!(panda_core_f32_8, f32, robot("panda.urdf"), GROUPS, identification: false, motors: false);
    assert_eq!(checked, table(false, false));
    assert_f32("panda core f32 lanes 8", f32_errors!(panda_core_f32_8, panda4, robot("panda.urdf"), STATES));
}

// The f64 batch modules' scalar functions are the plain ones: checked against the reference.
#[test]
fn batch_modules_scalar_functions_match_newton_euler() {
    check_against_reference!(panda4, robot("panda.urdf"), 10);
}

// Coulomb friction's smooth form, whose tanh each target computes its own way: std's in f64
// and f32, the core-only one of `kernel_tanh.rs` without std, lane by lane in a batch.
mod motor_smooth4 {
    dyngen_macros::dynamics!("robots/motor_pendulum.toml", smooth_coulomb = 0.05, lanes = 4);
}
mod motor_smooth_core {
    dyngen_macros::dynamics!("robots/motor_pendulum.toml", smooth_coulomb = 0.05, std = false);
}
mod motor_smooth_core_f32_8 {
    dyngen_macros::dynamics!(
        "robots/motor_pendulum.toml",
        smooth_coulomb = 0.05,
        std = false,
        scalar = "f32",
        lanes = 8
    );
}

#[test]
fn smooth_coulomb_on_every_target() {
    big_stack(|| {
        let robot = || {
            let mut r = dyngen_tests::test_robot("motor_pendulum.toml");
            r.smooth_coulomb = Some(0.05);
            r
        };
        let checked = check_lanes!(motor_smooth4, f64, robot(), GROUPS, identification: true, motors: true);
        assert_eq!(checked, table(true, true));
        check_against_reference!(motor_smooth4, robot(), 10);
        // The core tanh is within a few ulps of std's: so is the friction, over its knee.
        for k in -300..=300 {
            let qd = f64::from(k) * 1e-3;
            let (b, b_core) = (motor_smooth4::friction(&[qd])[0], motor_smooth_core::friction(&[qd])[0]);
            assert!((b - b_core).abs() <= 1e-15 * b.abs().max(1e-3), "b({qd}): {b} vs {b_core} without std");
            let b32 = motor_smooth_core_f32_8::friction(&[qd as f32])[0];
            assert!((f64::from(b32) - b).abs() <= 1e-6 * b.abs().max(1e-3), "b({qd}): {b} vs {b32} in f32");
        }
        let checked = check_lanes!(motor_smooth_core_f32_8, f32, robot(), GROUPS, identification: true, motors: true);
        assert_eq!(checked, table(true, true));
        // One joint: each error is relative to one value, and qdd = (tau - G - b) / D cancels.
        let [_, g, tau, qdd] = f32_errors!(motor_smooth_core_f32_8, motor_smooth4, robot(), STATES);
        eprintln!("motor smooth core f32 lanes 8: G {g:.1e}, tau {tau:.1e}, qdd {qdd:.1e}");
        assert!(g <= F32_BOUND && tau <= F32_BOUND && qdd <= 10.0 * F32_BOUND);
    });
}
