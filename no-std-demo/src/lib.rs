//! The emitted code with `std = false` in a `#![no_std]` crate, as a joint controller on a
//! microcontroller would use it. This crate builds in CI, so that no std call can slip back
//! into the core-only kernel or the functions.
#![cfg_attr(not(test), no_std)]

/// The PUMA 560, core only.
#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
pub mod puma {
    dyngen_macros::dynamics!("../robots/puma560.toml", std = false);
}

/// The Franka Panda to its hand, core only.
pub mod panda {
    dyngen_macros::dynamics!("../robots/panda.urdf", tip = "panda_hand", std = false);
}

/// The PUMA 560 in single precision, core only, with eight-state batches: for a Cortex-M4F or
/// any FPU without f64, and the embedded-SIMD case (`std = false, scalar = "f32", lanes = 8`).
#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
pub mod puma_f32 {
    dyngen_macros::dynamics!(
        "../robots/puma560.toml",
        std = false,
        scalar = "f32",
        lanes = 8,
        identification = false,
        derivatives = false
    );
}

/// Gravity compensation in f32, `tau = G(q)`: the single-precision inner loop.
pub fn gravity_compensation(q: &[f32; puma_f32::DOF]) -> [f32; puma_f32::DOF] {
    puma_f32::gravity(q)
}

/// A computed-torque law, `tau = D(q) (qdd_d + kp e + kd e') + h(q, qd)`, allocation-free and
/// core only: what a controller's inner loop calls.
pub fn computed_torque(
    q: &[f64; puma::DOF],
    qd: &[f64; puma::DOF],
    q_d: &[f64; puma::DOF],
    qd_d: &[f64; puma::DOF],
    qdd_d: &[f64; puma::DOF],
    gains: (f64, f64),
) -> [f64; puma::DOF] {
    let (kp, kd) = gains;
    let v: [f64; puma::DOF] = core::array::from_fn(|i| qdd_d[i] + kp * (q_d[i] - q[i]) + kd * (qd_d[i] - qd[i]));
    puma::inverse_dynamics(q, qd, &v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the desired state the law is the inverse dynamics of the desired acceleration.
    #[test]
    fn computed_torque_at_the_target_is_the_inverse_dynamics() {
        let (q, qd, qdd) = ([0.1, 0.5, -0.3, 0.2, 0.4, -0.1], [0.2; 6], [0.3; 6]);
        assert_eq!(computed_torque(&q, &qd, &q, &qd, &qdd, (100.0, 20.0)), puma::inverse_dynamics(&q, &qd, &qdd));
        let p = panda::gravity(&[0.0, -0.7, 0.0, -2.3, 0.0, 1.6, 0.8]);
        assert!(p.iter().all(|v| v.is_finite()));
        let q32 = q.map(|v| v as f32);
        let g = puma::gravity(&q);
        for (a, b) in gravity_compensation(&q32).iter().zip(g) {
            assert!((f64::from(*a) - b).abs() <= 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
        }
    }
}
