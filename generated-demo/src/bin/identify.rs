//! A worked identification of the PUMA 560's base parameters, the loop a user runs on a real
//! robot with measured torques:
//! 1. pick an exciting trajectory: a finite Fourier series per joint (Swevers et al.), inside
//!    the joint limits, the best-conditioned of a few random candidates;
//! 2. "measure" the torques: `inverse_dynamics` along it, plus 1 % Gaussian noise;
//! 3. estimate the base parameters by least squares on the stacked `base_regressor`;
//! 4. compare each estimate with the true value `base_parameters(&PARAMS)`;
//! 5. predict the torques of a second trajectory from the estimate, and plot them against the
//!    measured ones (`docs/identification.svg`).
//!
//! `cargo run -p generated-demo --release --bin identify`

// Index loops mirror the subscripts of the parameters and joints.
#![allow(clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector};

#[allow(deprecated)] // the file relaxes its consistency checks: known warnings
mod puma {
    dyngen_macros::dynamics!("../robots/puma560.toml");
}

const N: usize = puma::DOF;
/// Harmonics per joint.
const HARMONICS: usize = 5;
/// The fundamental frequency (Hz): the trajectory repeats every 10 s.
const FUNDAMENTAL: f64 = 0.1;
/// Sampling rate (Hz) and length (s) of a measurement.
const RATE: f64 = 100.0;
const SECONDS: f64 = 10.0;
/// Candidate trajectories tried; the best-conditioned is kept.
const CANDIDATES: usize = 24;
/// Relative noise on each measured torque: 1 % of that joint's RMS torque.
const NOISE: f64 = 0.01;

/// A deterministic generator (SplitMix64), uniform and Gaussian.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Box-Muller.
    fn gaussian(&mut self) -> f64 {
        let (u, v) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

/// `q_i(t) = q0_i + sum_l a_il/(w l) sin(w l t) - b_il/(w l) cos(w l t)`, with its derivatives.
#[derive(Clone, Debug)]
struct Fourier {
    q0: [f64; N],
    a: [[f64; HARMONICS]; N],
    b: [[f64; HARMONICS]; N],
}

impl Fourier {
    /// Random coefficients, then scaled per joint so that the motion stays within 80 % of the
    /// joint's range about its middle (and within 1.2 rad of it).
    fn random(rng: &mut Rng) -> Fourier {
        let mut f = Fourier { q0: [0.0; N], a: [[0.0; HARMONICS]; N], b: [[0.0; HARMONICS]; N] };
        for i in 0..N {
            for l in 0..HARMONICS {
                f.a[i][l] = rng.uniform() * 2.0 - 1.0;
                f.b[i][l] = rng.uniform() * 2.0 - 1.0;
            }
            let [lo, hi] = limits(i);
            f.q0[i] = 0.5 * (lo + hi);
            let reach = (0.4 * (hi - lo)).min(1.2);
            let peak = (0..(SECONDS * RATE) as usize)
                .map(|k| (f.at(k as f64 / RATE).0[i] - f.q0[i]).abs())
                .fold(0.0, f64::max);
            let s = reach / peak.max(1e-9);
            for l in 0..HARMONICS {
                f.a[i][l] *= s;
                f.b[i][l] *= s;
            }
        }
        f
    }

    fn at(&self, t: f64) -> ([f64; N], [f64; N], [f64; N]) {
        let w = 2.0 * std::f64::consts::PI * FUNDAMENTAL;
        let (mut q, mut qd, mut qdd) = (self.q0, [0.0; N], [0.0; N]);
        for i in 0..N {
            for l in 0..HARMONICS {
                let wl = w * (l + 1) as f64;
                let (s, c) = (wl * t).sin_cos();
                let (a, b) = (self.a[i][l], self.b[i][l]);
                q[i] += a / wl * s - b / wl * c;
                qd[i] += a * c + b * s;
                qdd[i] += -a * wl * s + b * wl * c;
            }
        }
        (q, qd, qdd)
    }

    /// The trajectory sampled at `RATE / every` over its `SECONDS`.
    fn samples(&self, every: usize) -> Vec<([f64; N], [f64; N], [f64; N])> {
        (0..(SECONDS * RATE) as usize).step_by(every).map(|k| self.at(k as f64 / RATE)).collect()
    }
}

/// Joint i's limits (rad), as the robot file gives them.
fn limits(i: usize) -> [f64; 2] {
    static LIMITS: std::sync::OnceLock<Vec<[f64; 2]>> = std::sync::OnceLock::new();
    LIMITS.get_or_init(|| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/puma560.toml");
        let robot = dyngen::load(&path, "robots/puma560.toml").unwrap_or_else(|e| panic!("{e}"));
        robot.joints.iter().map(|j| j.limits.unwrap_or([-std::f64::consts::PI, std::f64::consts::PI])).collect()
    })[i]
}

/// The base regressor stacked over samples, `rows = N * samples`.
fn stack(samples: &[([f64; N], [f64; N], [f64; N])]) -> DMatrix<f64> {
    let mut w = DMatrix::zeros(N * samples.len(), puma::NBASE);
    for (s, (q, qd, qdd)) in samples.iter().enumerate() {
        let y = puma::base_regressor(q, qd, qdd);
        for i in 0..N {
            for k in 0..puma::NBASE {
                w[(s * N + i, k)] = y[i][k];
            }
        }
    }
    w
}

/// The torques along `samples`, with Gaussian noise of `noise` times each joint's RMS torque.
fn measure(samples: &[([f64; N], [f64; N], [f64; N])], noise: f64, rng: &mut Rng) -> DVector<f64> {
    let clean: Vec<[f64; N]> = samples.iter().map(|(q, qd, qdd)| puma::inverse_dynamics(q, qd, qdd)).collect();
    let rms: Vec<f64> =
        (0..N).map(|i| (clean.iter().map(|t| t[i] * t[i]).sum::<f64>() / clean.len() as f64).sqrt()).collect();
    DVector::from_iterator(
        N * samples.len(),
        clean.iter().flat_map(|t| (0..N).map(|i| t[i] + noise * rms[i] * rng.gaussian()).collect::<Vec<_>>()),
    )
}

/// The condition number of the base regressor stacked along a trajectory, with its columns
/// scaled to unit length (so that it measures excitation, not units).
fn condition(w: &DMatrix<f64>) -> f64 {
    let mut w = w.clone();
    for mut c in w.column_iter_mut() {
        let n = c.norm();
        if n > 0.0 {
            c /= n;
        }
    }
    let sv = w.svd(false, false).singular_values;
    sv.max() / sv.min()
}

/// The result of one identification.
struct Identification {
    /// The chosen trajectory's condition number.
    condition: f64,
    /// Estimated base parameters and their standard deviations.
    estimate: DVector<f64>,
    deviation: DVector<f64>,
    /// The second trajectory: measured and predicted torques, sample-major.
    measured: DVector<f64>,
    predicted: DVector<f64>,
}

/// Identifies the base parameters from the best of `candidates` trajectories, each sampled at
/// `RATE / every`.
fn identify(noise: f64, seed: u64, candidates: usize, every: usize) -> Identification {
    let mut rng = Rng(seed);
    let best = (0..candidates)
        .map(|_| {
            let f = Fourier::random(&mut rng);
            let c = condition(&stack(&f.samples(every)[..200 / every]));
            (c, f)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("candidates");
    let samples = best.1.samples(every);
    let w = stack(&samples);
    let tau = measure(&samples, noise, &mut rng);
    let svd = w.clone().svd(true, true);
    let estimate = svd.solve(&tau, 1e-12).expect("the SVD solves");
    // The covariance sigma^2 (W^T W)^-1, sigma^2 from the residual.
    let residual = &tau - &w * &estimate;
    let dof = (w.nrows() - w.ncols()) as f64;
    let sigma2 = residual.norm_squared() / dof;
    let vt = svd.v_t.as_ref().expect("V^T");
    let sv = &svd.singular_values;
    let deviation = DVector::from_fn(puma::NBASE, |k, _| {
        (sigma2 * (0..sv.len()).map(|j| (vt[(j, k)] / sv[j]).powi(2)).sum::<f64>()).sqrt()
    });
    let validation = Fourier::random(&mut rng).samples(every);
    let measured = measure(&validation, noise, &mut rng);
    let predicted = stack(&validation) * &estimate;
    Identification { condition: condition(&w), estimate, deviation, measured, predicted }
}

fn plot(path: &std::path::Path, id: &Identification) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (1000, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 2));
    let samples = id.measured.len() / N;
    for (i, panel) in panels.iter().enumerate() {
        let series = |v: &DVector<f64>| -> Vec<(f64, f64)> {
            (0..samples).step_by(2).map(|s| (s as f64 / RATE, v[s * N + i])).collect()
        };
        let (m, p) = (series(&id.measured), series(&id.predicted));
        let (lo, hi) = m.iter().chain(&p).fold((f64::MAX, f64::MIN), |(lo, hi), &(_, v)| (lo.min(v), hi.max(v)));
        let pad = 0.05 * (hi - lo).max(1e-3);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("joint {}: measured (grey) and predicted (blue) torque, N m", i + 1), ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(25)
            .y_label_area_size(45)
            .build_cartesian_2d(0.0..SECONDS, lo - pad..hi + pad)?;
        chart.configure_mesh().x_desc("t (s)").draw()?;
        chart.draw_series(LineSeries::new(m, RGBColor(150, 150, 150).stroke_width(2)))?;
        chart.draw_series(LineSeries::new(p, BLUE.stroke_width(1)))?;
    }
    root.present()?;
    Ok(())
}

fn main() {
    let id = identify(NOISE, 2026, CANDIDATES, 1);
    let truth = puma::base_parameters(&puma::PARAMS);
    println!("PUMA 560: {} standard parameters, {} base parameters", puma::NPARAMS, puma::NBASE);
    println!(
        "trajectory: {HARMONICS} harmonics of {FUNDAMENTAL} Hz per joint, {SECONDS} s at {RATE} Hz, best of {CANDIDATES}"
    );
    println!("condition number of the stacked base regressor (unit columns): {:.1}", id.condition);
    println!("measured torques: inverse_dynamics + {:.0} % Gaussian noise\n", NOISE * 100.0);
    println!("{:>3}  {:>12}  {:>12}  {:>10}  {:>9}  base parameter", "#", "true", "estimate", "rel. error", "rel. std");
    for k in 0..puma::NBASE {
        let (t, e, d) = (truth[k], id.estimate[k], id.deviation[k]);
        let rel = |x: f64| if t.abs() > 1e-9 { format!("{:.2e}", x / t.abs()) } else { "(true 0)".into() };
        println!(
            "{:>3}  {:>12.6}  {:>12.6}  {:>10}  {:>9}  {}",
            k + 1,
            t,
            e,
            rel((e - t).abs()),
            rel(d),
            puma::BASE_PARAM_NAMES[k]
        );
    }
    println!("\nprediction on a second trajectory (RMS error / RMS torque):");
    let samples = id.measured.len() / N;
    for i in 0..N {
        let (mut err, mut sig) = (0.0, 0.0);
        for s in 0..samples {
            err += (id.measured[s * N + i] - id.predicted[s * N + i]).powi(2);
            sig += id.measured[s * N + i].powi(2);
        }
        println!("  joint {}: {:.2} %", i + 1, 100.0 * (err / sig).sqrt());
    }
    let svg = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/identification.svg");
    match plot(&svg, &id) {
        Ok(()) => println!("plot: docs/identification.svg"),
        Err(e) => eprintln!("cannot write {}: {e}", svg.display()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every fourth sample (250 a trajectory, 25 Hz, 1500 rows for the base parameters): the
    /// test takes 3 s instead of 13 s in a dev build, where nalgebra's SVD is unoptimised. The
    /// demo itself takes every sample.
    const EVERY: usize = 4;

    /// Without noise the estimate is the truth; with 1 % noise the prediction on an unseen
    /// trajectory is within a few percent.
    #[test]
    fn identification_recovers_the_base_parameters() {
        let truth = puma::base_parameters(&puma::PARAMS);
        let exact = identify(0.0, 7, 2, EVERY);
        let scale = truth.iter().fold(0.0f64, |a, t| a.max(t.abs()));
        for k in 0..puma::NBASE {
            assert!(
                (exact.estimate[k] - truth[k]).abs() < 1e-8 * scale,
                "{}: {} vs {}",
                puma::BASE_PARAM_NAMES[k],
                exact.estimate[k],
                truth[k]
            );
        }
        let noisy = identify(NOISE, 7, 2, EVERY);
        let err = (&noisy.measured - &noisy.predicted).norm() / noisy.measured.norm();
        assert!(err < 0.03, "prediction error {err}");
    }
}
