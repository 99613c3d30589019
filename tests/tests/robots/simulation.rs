//! The emitted integrators and the DC-motor model: energy conservation without friction,
//! dissipation with it, the convergence orders of RK4 and semi-implicit Euler, and the motor
//! functions against each other and against the 1-DOF closed form; Coulomb friction's smooth
//! form against its closed form and the reference, and against the sign form's chatter.

use crate::robots::{motor_pendulum, planar2, puma560 as puma, sprung};
use dyngen_tests::Rng;

mod wrist_sign {
    dyngen_macros::dynamics!("robots/wrist.toml", identification = false);
}
mod wrist_smooth {
    dyngen_macros::dynamics!("robots/wrist.toml", smooth_coulomb = 0.1, identification = false);
}
/// Asymmetric Coulomb levels through a negative gear ratio, in the smooth form.
mod motor_smooth {
    dyngen_macros::dynamics!("robots/motor_pendulum.toml", smooth_coulomb = 0.05);
}

type Step<const N: usize> = fn(&[f64; N], &[f64; N], &[f64; N], f64) -> ([f64; N], [f64; N]);

/// Integrates from rest for `steps` steps of `dt`, returning the final state and the largest
/// deviation of `energy` from its initial value.
fn run<const N: usize>(
    step: Step<N>,
    q0: [f64; N],
    steps: usize,
    dt: f64,
    energy: impl Fn(&[f64; N], &[f64; N]) -> f64,
) -> ([f64; N], [f64; N], f64) {
    let (mut q, mut qd) = (q0, [0.0; N]);
    let e0 = energy(&q, &qd);
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        (q, qd) = step(&q, &qd, &[0.0; N], dt);
        worst = worst.max((energy(&q, &qd) - e0).abs());
    }
    (q, qd, worst)
}

/// Springs store energy: without friction, RK4 keeps the kinetic energy plus gravity's and the
/// springs' (`potential_energy`); the springs alone would swing the arm from rest at its
/// reference, and gravity alone too, so the test fails if either term is missing from it.
#[test]
fn frictionless_rk4_conserves_energy_with_springs() {
    let energy = |q: &[f64; 3], qd: &[f64; 3]| sprung::kinetic_energy(q, qd) + sprung::potential_energy(q);
    let pose = [1.0, -0.1, 2.0];
    let (q, _, drift) = run(sprung::rk4_step_frictionless, pose, 4000, 5e-4, energy);
    let moved: f64 = q.iter().zip(&pose).map(|(a, b)| (a - b).abs()).sum();
    assert!(moved > 0.1, "the arm swings: {q:?}");
    let scale = sprung::potential_energy(&pose).abs().max(1.0);
    assert!(drift < 1e-7 * scale, "energy drift {drift:e} of {scale}");
    // The spring's share: k (q - q_ref)^2 / 2 at each joint, beside gravity's.
    let at_ref = [20f64.to_radians(), 0.05, 0.0];
    let s = sprung::spring(&pose);
    let want = [12.0 * (pose[0] - at_ref[0]), 150.0 * (pose[1] - at_ref[1]), 0.8 * pose[2]];
    for k in 0..3 {
        assert!((s[k] - want[k]).abs() < 1e-12, "spring {k}: {} against {}", s[k], want[k]);
    }
    // The regressor holds the inertial and friction parameters; the springs come on top.
    let (qd, qdd) = ([0.3, -0.2, 0.5], [1.0, 0.4, -2.0]);
    let y = sprung::regressor(&pose, &qd, &qdd);
    let tau = sprung::inverse_dynamics(&pose, &qd, &qdd);
    for k in 0..3 {
        let linear: f64 = y[k].iter().zip(&sprung::PARAMS).map(|(a, b)| a * b).sum();
        assert!((linear + s[k] - tau[k]).abs() < 1e-9 * tau[k].abs().max(1.0), "joint {k}");
    }
}

fn puma_energy(q: &[f64; 6], qd: &[f64; 6]) -> f64 {
    puma::kinetic_energy(q, qd) + puma::potential_energy(q)
}

const POSE: [f64; 6] = [0.0, 0.3, -0.5, 0.2, 0.8, 0.1];

#[test]
fn frictionless_rk4_conserves_energy() {
    // The demo's run: the PUMA released at rest, 2 s at 1 ms. It swings through about 25 J.
    let (q, _, drift) = run(puma::rk4_step_frictionless, POSE, 2000, 1e-3, puma_energy);
    let swing = puma::potential_energy(&POSE) - puma::potential_energy(&q);
    assert!(swing.abs() > 1.0, "the arm must actually move");
    assert!(drift < 1e-8, "energy drift {drift:e} J");
    let (_, _, drift2) = run(planar2::rk4_step_frictionless, [0.3, 0.2], 2000, 1e-3, |q, qd| {
        planar2::kinetic_energy(q, qd) + planar2::potential_energy(q)
    });
    assert!(drift2 < 1e-5, "planar2 energy drift {drift2:e} J");
}

#[test]
fn friction_dissipates() {
    let (q, qd, _) = run(puma::rk4_step, POSE, 2000, 1e-3, puma_energy);
    let (qf, qdf, _) = run(puma::rk4_step_frictionless, POSE, 2000, 1e-3, puma_energy);
    assert!(puma_energy(&q, &qd) < puma_energy(&POSE, &[0.0; 6]) - 1.0, "friction takes energy out");
    assert!(puma::kinetic_energy(&q, &qd) < puma::kinetic_energy(&qf, &qdf));
}

/// The error at t = 0.5 s against a fine RK4 reference, for step sizes h, h/2, h/4.
fn order(step: Step<6>) -> f64 {
    let at = |step: Step<6>, n: usize| run(step, POSE, n, 0.5 / n as f64, puma_energy).0;
    let reference = at(puma::rk4_step_frictionless, 4000);
    let err = |n: usize| -> f64 {
        let q = at(step, n);
        q.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    };
    let (e1, e2, e3) = (err(25), err(50), err(100));
    ((e1 / e2).log2() + (e2 / e3).log2()) / 2.0
}

#[test]
fn integrators_converge_at_their_order() {
    let rk4 = order(puma::rk4_step_frictionless);
    assert!((3.6..4.4).contains(&rk4), "RK4 order {rk4}");
    let euler = order(puma::semi_implicit_euler_step_frictionless);
    assert!((0.8..1.2).contains(&euler), "semi-implicit Euler order {euler}");
}

#[test]
fn motor_voltages_and_voltage_dynamics_are_inverse() {
    let r = dyngen_tests::robot("puma560.toml");
    let mut rng = Rng::new(3);
    for _ in 0..100 {
        let q: [f64; 6] = rng.positions(&r).try_into().unwrap();
        let qd: [f64; 6] = rng.vec(6, -2.0, 2.0).try_into().unwrap();
        let qdd: [f64; 6] = rng.vec(6, -3.0, 3.0).try_into().unwrap();
        let v = puma::motor_voltages(&q, &qd, &qdd);
        let back = puma::forward_dynamics_voltage(&q, &qd, &v);
        for i in 0..6 {
            assert!((back[i] - qdd[i]).abs() < 1e-9 * qdd[i].abs().max(1.0), "{back:?} vs {qdd:?}");
        }
    }
}

#[test]
fn motor_pendulum_closed_form() {
    let (m, l, g) = (2.0, 0.5, 9.81);
    let (jm, n, b, cp, cm) = (1e-4, -50.0f64, 2e-4, 0.02, -0.03);
    let (r, kt, ke) = (1.5, 0.12, 0.11);
    let mut rng = Rng::new(9);
    for _ in 0..200 {
        let (q, qd, qdd) = (rng.uniform(-3.0, 3.0), rng.uniform(-2.0, 2.0), rng.uniform(-4.0, 4.0));
        let coulomb = if qd > 0.0 { cp } else { cm };
        let tau = (m * l * l + n * n * jm) * qdd + m * g * l * q.cos() + n * n * b * qd + n.abs() * coulomb;
        let volts = r / (n * kt) * tau + n * ke * qd;
        let ours = motor_pendulum::motor_voltages(&[q], &[qd], &[qdd])[0];
        assert!((ours - volts).abs() < 1e-12 * volts.abs().max(1.0), "{ours} vs {volts}");
        // The lecture's form: (d + N^2 J_m) qdd + G + b + (N^2 K_T K_E / R) qd = (N K_T / R) V.
        let lhs = (m * l * l + n * n * jm) * qdd
            + m * g * l * q.cos()
            + n * n * b * qd
            + n.abs() * coulomb
            + n * n * kt * ke / r * qd;
        assert!((lhs - n * kt / r * volts).abs() < 1e-9 * lhs.abs().max(1.0));
        let back = motor_pendulum::forward_dynamics_voltage(&[q], &[qd], &[volts])[0];
        assert!((back - qdd).abs() < 1e-10 * qdd.abs().max(1.0));
    }
}

/// The README's computed-torque law: `inverse_dynamics(q, qd, qdd_ref + Kd ė + Kp e)` cancels
/// the PUMA's whole dynamics, friction included, so that each joint's error follows
/// `ë + Kd ė + Kp e = 0` exactly. Critically damped (Kp = ω², Kd = 2ω) from rest towards a
/// fixed reference: e(t) = e0 (1 + ω t) e^(-ω t). Simulated with RK4 under the torque held over
/// each 0.1 ms step.
#[test]
fn computed_torque_tracks_as_the_linear_error_dynamics() {
    let w = 8.0;
    let (kp, kd) = (w * w, 2.0 * w);
    let q_ref = [0.4, 0.9, -0.6, 0.3, 0.7, -0.2];
    let mut q = [0.0, 0.3, -0.5, 0.2, 0.8, 0.1];
    let mut qd = [0.0; 6];
    let e0: [f64; 6] = std::array::from_fn(|i| q_ref[i] - q[i]);
    let dt = 1e-4;
    let mut friction_work: f64 = 0.0;
    for step in 1..=10_000 {
        let qdd: [f64; 6] = std::array::from_fn(|i| kd * (0.0 - qd[i]) + kp * (q_ref[i] - q[i]));
        let tau = puma::inverse_dynamics(&q, &qd, &qdd);
        friction_work += puma::friction(&qd).iter().zip(&qd).map(|(b, v)| b * v).sum::<f64>() * dt;
        (q, qd) = puma::rk4_step(&q, &qd, &tau, dt);
        if step % 1000 == 0 {
            let t = step as f64 * dt;
            for i in 0..6 {
                let expected = e0[i] * (1.0 + w * t) * (-w * t).exp();
                let e = q_ref[i] - q[i];
                assert!(
                    (e - expected).abs() < 1e-3 * e0[i].abs(),
                    "joint {}: e({t}) = {e}, expected {expected}",
                    i + 1
                );
            }
        }
    }
    // The friction it compensated is not negligible: without it the errors would differ.
    assert!(friction_work > 0.05, "{friction_work}");
}

/// The smooth form of Coulomb friction on the wrist (c = 1 N m, s = 0.1 rad/s): b = tanh(qd / s)
/// exactly, tau = I qdd + b, and dtau/dqd = (1 - tanh^2) / s, its slope; the sign form gives
/// sign(qd), 0 at rest, and a zero slope.
#[test]
fn smooth_coulomb_closed_form() {
    let inertia = wrist_sign::mass_matrix(&[0.3])[0][0];
    assert!((inertia - 1.0 * 0.027568f64.powi(2)).abs() < 1e-18, "{inertia}");
    for qd in [-3.0, -0.25, -0.1, -0.01, -1e-6, 0.0, 1e-6, 0.01, 0.1, 0.25, 3.0] {
        let t = (qd / 0.1f64).tanh();
        let b = wrist_smooth::friction(&[qd])[0];
        assert!((b - t).abs() <= 4.0 * f64::EPSILON * t.abs(), "b({qd}) = {b}, tanh = {t}");
        let sign = wrist_sign::friction(&[qd])[0];
        assert_eq!(
            sign,
            if qd > 0.0 {
                1.0
            } else if qd < 0.0 {
                -1.0
            } else {
                0.0
            },
            "{qd}"
        );
        let (q, qdd) = (0.7, 2.5);
        let tau = wrist_smooth::inverse_dynamics(&[q], &[qd], &[qdd])[0];
        assert!((tau - (inertia * qdd + t)).abs() < 1e-14, "{tau}");
        let (_, dqd) = wrist_smooth::inverse_dynamics_derivatives(&[q], &[qd], &[qdd]);
        let slope = (1.0 - t * t) / 0.1;
        assert!((dqd[0][0] - slope).abs() <= 1e-12 * slope, "{} vs {slope}", dqd[0][0]);
        assert_eq!(wrist_sign::inverse_dynamics_derivatives(&[q], &[qd], &[qdd]).1[0][0], 0.0);
    }
}

/// The reason for the smooth form: RK4 at dt = 1e-5 on the light wrist, spun at 0.5 rad/s
/// and left to friction, which should stop it within 0.4 ms. With the sign form it never
/// stops: once the velocity is below c dt / (2 I) = 6.6e-3 rad/s, RK4's four stages see
/// alternating signs, their slopes cancel (-1 + 2 - 2 + 1), and the joint coasts on at
/// 4.4e-3 rad/s against a friction 1300 times its inertia. With the smooth form (s = 0.1 rad/s;
/// RK4 is stable for dt < 2.78 I s / c = 2.1e-4 s) the velocity falls to rest without changing
/// sign, and the kinetic energy never rises.
#[test]
fn smooth_coulomb_does_not_chatter_under_rk4() {
    let (dt, steps) = (1e-5, 20_000);
    let run = |step: Step<1>| {
        let (mut q, mut qd) = ([0.0], [0.5]);
        let (mut flips, mut rises, mut peak_after) = (0, 0, 0.0f64);
        for k in 0..steps {
            let (q1, qd1) = step(&q, &qd, &[0.0], dt);
            flips += usize::from(qd1[0] * qd[0] < 0.0);
            rises += usize::from(qd1[0].abs() > qd[0].abs());
            if k >= steps / 2 {
                peak_after = peak_after.max(qd1[0].abs());
            }
            (q, qd) = (q1, qd1);
        }
        (flips, rises, peak_after)
    };
    let (_, _, peak) = run(wrist_sign::rk4_step);
    assert!(peak > 1e-3, "the sign form leaves the joint moving at {peak} rad/s after 0.1 s");
    let (flips, rises, peak) = run(wrist_smooth::rk4_step);
    assert_eq!((flips, rises), (0, 0), "the smooth form decays monotonically");
    assert!(peak < 1e-6, "and comes to rest: {peak} rad/s after 0.1 s");
}

/// The smooth form with asymmetric levels (c+ = 0.02, c- = -0.03 motor-side through N = -50):
/// against the reference (`dyngen_tests::friction` with the file's scale), the derivatives
/// against central differences at any velocity, 0 included, and the regressor: tau = Y pi.
#[test]
fn smooth_coulomb_matches_the_reference_derivatives_and_regressor() {
    let mut r = dyngen_tests::test_robot("motor_pendulum.toml");
    r.smooth_coulomb = Some(0.05);
    dyngen_tests::check_against_reference!(motor_smooth, r.clone(), 50);
    dyngen_tests::check_derivatives!(motor_smooth, r.clone(), 20);
    dyngen_tests::check_identification!(motor_smooth, r.clone(), 20);
    // At rest the smooth form is 0 and its slope is (c+ - c-) |N| / (2 s) = 25.
    assert_eq!(motor_smooth::friction(&[0.0]), [0.0]);
    let (_, dqd) = motor_smooth::inverse_dynamics_derivatives(&[0.1], &[0.0], &[0.0]);
    let viscous = 50.0 * 50.0 * 2e-4;
    assert!((dqd[0][0] - (viscous + 50.0 * 0.05 / (2.0 * 0.05))).abs() < 1e-12, "{}", dqd[0][0]);
    // Friction opposes motion at every velocity.
    for k in -100..=100 {
        let qd = f64::from(k) * 0.003;
        assert!(motor_smooth::friction(&[qd])[0] * qd >= 0.0, "{qd}");
    }
}
