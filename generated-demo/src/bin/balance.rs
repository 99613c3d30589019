//! solo12 balancing on its four feet under a discrete-time LQR computed from the contact
//! dynamics' derivatives, against the joint-space PD of the quadruped demo:
//! `cargo run -p generated-demo --release --bin balance`.
//!
//! The feet are rigid point contacts held at their spots by Baumgarte stabilisation
//! (`contact_dynamics_stabilised`, kp = 400, kd = 40), so that the integrator's drift off the
//! constraint decays instead of accumulating. Both controllers start from the same gravity
//! compensation (the feet carry the base's rows of g(q), the joints the rest).
//!
//! - The LQR: the model `x+ = A x + B u` of one semi-implicit Euler step (1 ms) about the
//!   standing pose, x the tangent-space state `(dq, v)` (36) and u the joint torques (12), with
//!   A and B from `contact_dynamics_stabilised_derivatives` (dqdd/dq in the tangent space,
//!   dqdd/dv, dqdd/dtau); the Riccati equation solved by the doubling algorithm, once, before
//!   the run; then `tau = tau_hold - K x` every step.
//! - The PD: `tau = tau_hold + kp (posture - q_j) - kd v_j` on the joints, the quadruped demo's
//!   gains (4, 0.15).
//!
//! At 0.3 s the base is pushed sideways for 0.1 s, by 16 N by default (0.65 of the robot's
//! weight: the hardest push, to the newton, under which the LQR keeps every foot loaded) or by
//! the newtons the first argument gives (`-- 40`); the run lasts 3 s. It prints what each controller does, and writes
//! docs/balance.svg: the base's height and roll and the smallest vertical contact force for
//! both. The contacts are bilateral: a negative vertical force is a foot that would have
//! lifted, which the model does not follow, and the printout says so.

use nalgebra::{DMatrix, DVector, Vector3};

#[path = "standing/mod.rs"]
mod standing;
use standing::{FEET, NQ, NV, POSTURE, orientation, solo, standing};

const NJ: usize = solo::NJ;
const DT: f64 = 1e-3;
const SECONDS: f64 = 3.0;
/// The push: from, to (s), and the default sideways force (N, world y), which the first
/// argument replaces (`-- 40`).
const PUSH: (f64, f64, f64) = (0.3, 0.4, 16.0);
/// Baumgarte's gains on the feet (1/s^2, 1/s).
const HOLD: (f64, f64) = (400.0, 40.0);
/// The quadruped demo's joint PD gains.
const PD: (f64, f64) = (4.0, 0.15);

/// The joint torques that hold the posture against gravity ([`standing::compensation`]).
fn compensation(q: &[f64; NQ]) -> [f64; NV] {
    standing::compensation(q).0
}

/// q's offset from q0 in the tangent space at q0 (first order on the base's position, as the
/// free flyer's v is in the base frame; exact on its turn): `[R0^T dp, log(R0^T R), dq_j]`.
fn offset(q0: &[f64; NQ], q: &[f64; NQ]) -> [f64; NV] {
    let (r0, r) = (orientation(q0), orientation(q));
    let dp = r0.inverse() * Vector3::new(q[0] - q0[0], q[1] - q0[1], q[2] - q0[2]);
    let turn = (r0.inverse() * r).scaled_axis();
    std::array::from_fn(|k| match k {
        0..3 => dp[k],
        3..6 => turn[k - 3],
        _ => q[k + 1] - q0[k + 1],
    })
}

/// The stabilisation's references: the feet's spots at q0.
fn spots(q0: &[f64; NQ]) -> [[f64; 3]; FEET] {
    let poses = solo::frame_poses(q0);
    std::array::from_fn(|i| std::array::from_fn(|r| poses[i][r][3]))
}

/// The discrete LQR gain K (NJ x 2 NV) about (q0, v = 0, hold): one semi-implicit Euler step,
/// `v+ = v + dt a`, `dq+ = dq + dt v+`, linearised with the contact dynamics' derivatives.
/// Returns K and the spectral radius of the closed loop `A - B K`.
fn lqr(q0: &[f64; NQ], hold: &[f64; NV], references: &[[f64; 3]; FEET]) -> (DMatrix<f64>, f64) {
    let (da_dq, da_dv, da_dtau, ..) =
        solo::contact_dynamics_stabilised_derivatives(q0, &[0.0; NV], hold, &[true; FEET], references, HOLD.0, HOLD.1);
    let aq = DMatrix::from_fn(NV, NV, |i, j| da_dq[i][j]);
    let av = DMatrix::from_fn(NV, NV, |i, j| da_dv[i][j]);
    let bu = DMatrix::from_fn(NV, NJ, |i, j| da_dtau[i][6 + j]);
    let eye = DMatrix::<f64>::identity(NV, NV);
    let vel = &eye + &av * DT; // dv+/dv
    let mut a = DMatrix::<f64>::zeros(2 * NV, 2 * NV);
    a.view_mut((0, 0), (NV, NV)).copy_from(&(&eye + &aq * (DT * DT)));
    a.view_mut((0, NV), (NV, NV)).copy_from(&(&vel * DT));
    a.view_mut((NV, 0), (NV, NV)).copy_from(&(&aq * DT));
    a.view_mut((NV, NV), (NV, NV)).copy_from(&vel);
    let mut b = DMatrix::<f64>::zeros(2 * NV, NJ);
    b.view_mut((0, 0), (NV, NJ)).copy_from(&(&bu * (DT * DT)));
    b.view_mut((NV, 0), (NV, NJ)).copy_from(&(&bu * DT));
    // The cost: the base's pose most, the joints' posture, the velocities, the torques.
    let q_cost = DMatrix::from_diagonal(&DVector::from_fn(2 * NV, |k, _| match k {
        0..6 => 100.0,
        6..NV => 1.0,
        _ if k < NV + 6 => 1.0,
        _ => 0.01,
    }));
    let r_cost = DMatrix::<f64>::identity(NJ, NJ) * 0.1;
    let p = riccati(&a, &b, &q_cost, &r_cost);
    let gain = (&r_cost + b.transpose() * &p * &b).lu().solve(&(b.transpose() * &p * &a));
    let gain = gain.expect("R + B^T P B is positive definite");
    // The spectral radius by Gelfand's formula, |(A - B K)^n|^(1/n) for n = 2^20 steps (17
    // minutes of the loop), squaring and rescaling: log |M^(2^k)| = 2 log |M^(2^(k-1))| + log s.
    let mut m = &a - &b * &gain;
    let mut log = 0.0;
    for _ in 0..20 {
        m = &m * &m;
        let s = m.norm();
        m /= s;
        log = 2.0 * log + s.ln();
    }
    (gain, (log / f64::from(1u32 << 20)).exp())
}

/// The discrete algebraic Riccati equation's solution P, by the structure-preserving doubling
/// algorithm: `A_k+1 = A_k W A_k`, `G_k+1 = G_k + A_k W G_k A_k^T`, `H_k+1 = H_k + A_k^T H_k W
/// A_k` with `W = (1 + G_k H_k)^-1`, from `(A, B R^-1 B^T, Q)`; H converges to P quadratically.
fn riccati(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>, r: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let rinv = r.clone().try_inverse().expect("R is invertible");
    let (mut ak, mut g, mut h) = (a.clone(), b * rinv * b.transpose(), q.clone());
    for _ in 0..60 {
        let w = (DMatrix::identity(n, n) + &g * &h).try_inverse().expect("1 + G H is invertible");
        let next_a = &ak * &w * &ak;
        let next_g = &g + &ak * &w * &g * ak.transpose();
        let next_h = &h + ak.transpose() * &h * &w * &ak;
        let change = (&next_h - &h).norm() / next_h.norm();
        (ak, g, h) = (next_a, next_g, next_h);
        if change < 1e-13 {
            break;
        }
    }
    (&h + h.transpose()) / 2.0
}

struct Sample {
    t: f64,
    height: f64,
    roll: f64,
    /// The smallest of the four vertical contact forces.
    least: f64,
}

/// What a run did: its samples, and the largest joint torque it asked for.
struct Run {
    samples: Vec<Sample>,
    peak_torque: f64,
    drift: f64,
    deviation: f64,
}

/// A controller: the torques at (q, v).
type Controller<'a> = dyn Fn(&[f64; NQ], &[f64; NV]) -> [f64; NV] + 'a;

/// A plotted quantity: its title and its value at a sample.
type Quantity = (&'static str, fn(&Sample) -> f64);

/// Runs the push with `control(q, v) -> tau`.
fn run(q0: &[f64; NQ], references: &[[f64; 3]; FEET], push: f64, control: &Controller<'_>) -> Run {
    let (mut q, mut v) = (*q0, [0.0; NV]);
    let (mut samples, mut peak_torque) = (Vec::new(), 0.0f64);
    let steps = (SECONDS / DT).round() as usize;
    for step in 0..=steps {
        let t = step as f64 * DT;
        let mut tau = control(&q, &v);
        peak_torque = tau[6..].iter().fold(peak_torque, |m, x| m.max(x.abs()));
        if (PUSH.0..PUSH.1).contains(&t) {
            // The push on the base, world y, as the base's wrench in its own frame.
            let push = orientation(&q).inverse() * Vector3::new(0.0, push, 0.0);
            for (tau_k, f) in tau.iter_mut().zip(push.iter()) {
                *tau_k += f;
            }
        }
        let (a, f) = solo::contact_dynamics_stabilised(&q, &v, &tau, &[true; FEET], references, HOLD.0, HOLD.1);
        let least = f.iter().map(|f| f[2]).fold(f64::MAX, f64::min);
        samples.push(Sample { t, height: q[2], roll: orientation(&q).euler_angles().0, least });
        for k in 0..NV {
            v[k] += DT * a[k];
        }
        q = solo::integrate(&q, &v, DT);
    }
    let feet = solo::frame_poses(&q);
    let drift = (0..FEET)
        .map(|i| (0..3).map(|r| (feet[i][r][3] - references[i][r]).powi(2)).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    let deviation = offset(q0, &q)[..6].iter().map(|x| x * x).sum::<f64>().sqrt();
    Run { samples, peak_torque, drift, deviation }
}

fn report(name: &str, r: &Run) {
    let roll = r.samples.iter().map(|s| s.roll.abs()).fold(0.0, f64::max);
    let low = r.samples.iter().map(|s| s.height).fold(f64::MAX, f64::min);
    let least = r.samples.iter().map(|s| s.least).fold(f64::MAX, f64::min);
    let lifted = r.samples.iter().filter(|s| s.least < 0.0).count();
    let settled =
        r.samples.iter().rev().take_while(|s| s.roll.abs() < 0.2f64.to_radians()).last().map_or(f64::NAN, |s| s.t);
    let last = r.samples.last().expect("samples");
    println!("{name}:");
    println!(
        "  largest roll {:.2} deg, lowest base {:.4} m; after {SECONDS} s roll {:.3} deg, height {:.4} m, base {:.2e} off its pose (tangent norm)",
        roll.to_degrees(),
        low,
        last.roll.to_degrees(),
        last.height,
        r.deviation
    );
    println!(
        "  roll within 0.2 deg from {settled:.3} s on; peak joint torque {:.2} N m; feet {:.1e} m off their spots",
        r.peak_torque, r.drift
    );
    if lifted > 0 {
        println!(
            "  smallest vertical contact force {least:.2} N: negative for {} ms, where a foot would have lifted (the model's contacts are bilateral)",
            lifted
        );
    } else {
        println!("  smallest vertical contact force {least:.2} N: every foot stays loaded");
    }
}

fn main() {
    let push: f64 = match std::env::args().nth(1).map(|a| a.parse()) {
        None => PUSH.2,
        Some(Ok(f)) => f,
        Some(Err(_)) => {
            eprintln!("usage: balance [PUSH_NEWTONS]");
            std::process::exit(2);
        }
    };
    let q0 = standing();
    let hold = compensation(&q0);
    let references = spots(&q0);
    let mass = solo::centroidal_momentum_matrix(&q0)[0][0];
    println!(
        "solo12 on four feet: mass {mass:.3} kg, base at {:.4} m; pushed with {push} N sideways from {} s to {} s",
        q0[2], PUSH.0, PUSH.1
    );
    let started = std::time::Instant::now();
    let (gain, radius) = lqr(&q0, &hold, &references);
    println!(
        "LQR from contact_dynamics_stabilised_derivatives: K is {}x{}, computed in {:.1} ms; the closed loop's spectral radius {radius:.6} ({})",
        gain.nrows(),
        gain.ncols(),
        started.elapsed().as_secs_f64() * 1e3,
        if radius < 1.0 { "< 1: stable" } else { "not below 1: unstable" }
    );
    let lqr_control = |q: &[f64; NQ], v: &[f64; NV]| -> [f64; NV] {
        let dq = offset(&q0, q);
        let x = DVector::from_iterator(2 * NV, dq.iter().chain(v.iter()).copied());
        let u = &gain * x;
        std::array::from_fn(|k| if k < 6 { 0.0 } else { hold[k] - u[k - 6] })
    };
    let pd_control = |q: &[f64; NQ], v: &[f64; NV]| -> [f64; NV] {
        std::array::from_fn(|k| if k < 6 { 0.0 } else { hold[k] + PD.0 * (POSTURE[k - 6] - q[k + 1]) - PD.1 * v[k] })
    };
    let (with_lqr, with_pd) = (run(&q0, &references, push, &lqr_control), run(&q0, &references, push, &pd_control));
    report("LQR", &with_lqr);
    report(&format!("joint PD (kp {}, kd {})", PD.0, PD.1), &with_pd);
    let svg = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/balance.svg");
    match std::fs::create_dir_all(svg.parent().expect("a folder"))
        .map_err(Into::into)
        .and_then(|()| plot(&svg, push, &with_lqr, &with_pd))
    {
        Ok(()) => println!("plot: docs/balance.svg"),
        Err(e) => println!("(no plot: {e})"),
    }
}

/// Three panels over time, LQR (blue) and PD (red): the base's height, its roll, and the
/// smallest vertical contact force (below zero a foot would lift).
fn plot(path: &std::path::Path, push: f64, lqr: &Run, pd: &Run) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (900, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 1));
    let t_end = SECONDS;
    let series: [(&Run, RGBColor, &str); 2] = [(lqr, BLUE, "LQR"), (pd, RED, "joint PD")];
    let quantities: [Quantity; 3] = [
        ("base height (m)", |s| s.height),
        ("base roll (deg)", |s| s.roll.to_degrees()),
        ("smallest vertical contact force (N)", |s| s.least),
    ];
    for (panel, (title, value)) in panels.iter().zip(quantities) {
        let all = || series.iter().flat_map(|(r, ..)| r.samples.iter().map(value));
        let (lo, hi) = all().fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
        let pad = 0.05 * (hi - lo).max(1e-6);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("solo12 pushed with {push} N: {title}"), ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, lo - pad..hi + pad)?;
        chart.configure_mesh().x_desc("t (s)").draw()?;
        for (run, color, name) in series {
            chart
                .draw_series(LineSeries::new(
                    run.samples.iter().step_by(5).map(|s| (s.t, value(s))),
                    color.stroke_width(2),
                ))?
                .label(name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
        }
        chart.draw_series(DashedLineSeries::new(
            [(PUSH.0, lo - pad), (PUSH.0, hi + pad)],
            4,
            4,
            BLACK.stroke_width(1),
        ))?;
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    }
    root.present()?;
    Ok(())
}
