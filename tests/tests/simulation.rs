//! The emitted integrators and the DC-motor model: energy conservation without friction,
//! dissipation with it, the convergence orders of RK4 and semi-implicit Euler, and the motor
//! functions against each other and against the 1-DOF closed form.

use dyngen_tests::Rng;

#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma {
    dyngen_macros::dynamics!("../robots/puma560.toml");
}
mod planar2 {
    dyngen_macros::dynamics!("../robots/planar2.toml");
}
mod motor_pendulum {
    dyngen_macros::dynamics!("robots/motor_pendulum.toml");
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
