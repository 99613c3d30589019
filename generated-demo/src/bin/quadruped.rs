//! The quadruped solo12 (example-robot-data, on Pinocchio's free flyer) standing on its four
//! feet: `cargo run -p generated-demo --release --bin quadruped`.
//!
//! The feet are rigid point contacts (`contact_dynamics`). A joint-space PD controller holds
//! the standing posture, on top of the gravity compensation that the contacts make consistent:
//! at the posture, the base's six rows of `g(q)` are carried by the feet (the least-norm forces
//! with `J_b^T f = g_b`), and the joints take the rest, `tau_j = g_j - J_j^T f`. At 0.5 s the
//! base is pushed sideways (5 N for 0.2 s); the simulation runs 2 s at 1 ms steps
//! (semi-implicit Euler on the free flyer's group: `integrate`). It prints the contact forces
//! at rest, which carry m g, and writes docs/quadruped.svg: the base's height and roll, and the
//! four vertical contact forces.

use nalgebra::Vector3;

#[path = "standing/mod.rs"]
mod standing;
use standing::{FEET, NQ, NV, POSTURE, compensation, orientation, solo, standing};

const KP: f64 = 4.0;
const KD: f64 = 0.15;
const DT: f64 = 1e-3;
const PUSH: (f64, f64, f64) = (0.5, 0.7, 5.0);

struct Sample {
    t: f64,
    height: f64,
    roll: f64,
    forces: [f64; FEET],
}

fn main() {
    let q0 = standing();
    let (hold, f0) = compensation(&q0);
    let mass = solo::centroidal_momentum_matrix(&q0)[0][0];
    println!("solo12 on a free flyer: NQ = {NQ}, NV = {NV}, {FEET} feet {:?}", solo::FRAMES);
    println!("mass {mass:.4} kg; standing at base height {:.4} m", q0[2]);
    let contacts = [true; FEET];
    let (a, forces) = solo::contact_dynamics(&q0, &[0.0; NV], &hold, &contacts);
    let vertical: Vec<f64> = forces.iter().map(|f| f[2]).collect();
    let sum: f64 = vertical.iter().sum();
    println!(
        "at rest: vertical contact forces {:.4?} N, sum {sum:.6} N = m g {:.6} N; largest |qdd| {:.1e}",
        vertical,
        mass * 9.81,
        a.iter().fold(0.0f64, |m, x| m.max(x.abs()))
    );
    let least_norm: Vec<f64> = (0..FEET).map(|i| f0[3 * i + 2]).collect();
    println!("  (the compensation's least-norm forces: {least_norm:.4?} N)");

    let (mut q, mut v) = (q0, [0.0; NV]);
    let mut samples = Vec::new();
    let mut lowest: f64 = f64::MAX;
    let steps = (2.0 / DT).round() as usize;
    for step in 0..=steps {
        let t = step as f64 * DT;
        let mut tau = hold;
        for k in 6..NV {
            tau[k] += KP * (POSTURE[k - 6] - q[k + 1]) - KD * v[k];
        }
        if (PUSH.0..PUSH.1).contains(&t) {
            // A sideways push on the base, world y, as the base's wrench in its own frame.
            let push = orientation(&q).inverse() * Vector3::new(0.0, PUSH.2, 0.0);
            for (tau_k, f) in tau.iter_mut().zip(push.iter()) {
                *tau_k += f;
            }
        }
        let (a, f) = solo::contact_dynamics(&q, &v, &tau, &contacts);
        let forces: [f64; FEET] = std::array::from_fn(|i| f[i][2]);
        lowest = lowest.min(forces.iter().copied().fold(f64::MAX, f64::min));
        samples.push(Sample { t, height: q[2], roll: orientation(&q).euler_angles().0, forces });
        for k in 0..NV {
            v[k] += DT * a[k];
        }
        q = solo::integrate(&q, &v, DT);
    }
    let feet = solo::frame_poses(&q);
    let feet0 = solo::frame_poses(&q0);
    let slip = (0..FEET)
        .map(|i| (0..3).map(|r| (feet[i][r][3] - feet0[i][r][3]).powi(2)).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    let largest_roll = samples.iter().map(|s| s.roll.abs()).fold(0.0, f64::max);
    let last = samples.last().expect("samples");
    println!(
        "pushed sideways with {} N from {} s to {} s, 2 s at 1 ms (semi-implicit Euler on the group):",
        PUSH.2, PUSH.0, PUSH.1
    );
    println!(
        "  largest roll {:.2} deg; after 2 s height {:.4} m, roll {:.3} deg, vertical forces sum {:.4} N",
        largest_roll.to_degrees(),
        last.height,
        last.roll.to_degrees(),
        last.forces.iter().sum::<f64>()
    );
    println!(
        "  smallest vertical contact force {lowest:.3} N (the contacts are bilateral: it stays positive, so no foot would lift); the feet drift {:.2e} m from their spots",
        slip
    );
    let svg = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/quadruped.svg");
    match std::fs::create_dir_all(svg.parent().expect("a folder"))
        .map_err(Into::into)
        .and_then(|()| plot(&svg, &samples, mass))
    {
        Ok(()) => println!("  plot: docs/quadruped.svg"),
        Err(e) => println!("  (no plot: {e})"),
    }
}

/// Base height and roll (top), the four vertical contact forces and their sum against m g
/// (bottom).
fn plot(path: &std::path::Path, samples: &[Sample], mass: f64) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(330);
    let t_end = samples.last().map_or(1.0, |s| s.t);
    let (h_lo, h_hi) = samples.iter().fold((f64::MAX, f64::MIN), |(lo, hi), s| (lo.min(s.height), hi.max(s.height)));
    let r_hi = samples.iter().map(|s| s.roll.abs().to_degrees()).fold(0.1, f64::max);
    let mut chart = ChartBuilder::on(&top)
        .caption("solo12 pushed sideways: base height (m, blue, left) and roll (deg, red, right)", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .right_y_label_area_size(50)
        .build_cartesian_2d(0.0..t_end, h_lo - 1e-3..h_hi + 1e-3)?
        .set_secondary_coord(0.0..t_end, -1.2 * r_hi..1.2 * r_hi);
    chart.configure_mesh().x_desc("t (s)").draw()?;
    chart.configure_secondary_axes().draw()?;
    chart.draw_series(LineSeries::new(samples.iter().step_by(5).map(|s| (s.t, s.height)), BLUE.stroke_width(2)))?;
    chart.draw_secondary_series(LineSeries::new(
        samples.iter().step_by(5).map(|s| (s.t, s.roll.to_degrees())),
        RED.stroke_width(2),
    ))?;
    let weight = mass * 9.81;
    let f_hi = samples.iter().map(|s| s.forces.iter().sum::<f64>()).fold(weight, f64::max);
    let f_lo = samples.iter().flat_map(|s| s.forces).fold(0.0, f64::min);
    let mut forces = ChartBuilder::on(&bottom)
        .caption(
            "vertical contact forces (N): each foot, and their sum (black) against m g (dashed)",
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, f_lo - 1.0..f_hi + 2.0)?;
    forces.configure_mesh().x_desc("t (s)").draw()?;
    for (i, name) in solo::FRAMES.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        forces
            .draw_series(LineSeries::new(samples.iter().step_by(5).map(|s| (s.t, s.forces[i])), color.stroke_width(2)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    forces.draw_series(LineSeries::new(
        samples.iter().step_by(5).map(|s| (s.t, s.forces.iter().sum::<f64>())),
        BLACK.stroke_width(2),
    ))?;
    forces.draw_series(DashedLineSeries::new([(0.0, weight), (t_end, weight)], 6, 4, BLACK.stroke_width(1)))?;
    forces.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}
