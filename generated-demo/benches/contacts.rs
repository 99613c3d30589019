//! Time per call of the contact functions, every contact active, on Pinocchio's free flyer
//! without friction (Pinocchio's constraintDynamics leaves it out): solo12 on its four feet as
//! points, and the Talos humanoid (talos_reduced, which bench/pinocchio/contacts.sh copies into
//! target/pinocchio-bench/) on both soles as surfaces. bench/pinocchio/contacts.sh runs it beside
//! Pinocchio's native functions:
//! `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo --features tree-bench --bench contacts`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

mod common;
use common::states;

#[allow(dead_code)]
mod solo {
    dyngen_macros::dynamics!(
        "../tests/robots/solo12.urdf",
        floating_base = true,
        friction = false,
        identification = false,
        contact_derivatives = true,
        frames = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    );
}
#[allow(dead_code)]
mod talos {
    dyngen_macros::dynamics!(
        "../target/pinocchio-bench/talos_reduced.urdf",
        snap_tolerance = 1e-9,
        floating_base = true,
        friction = false,
        identification = false,
        contact_derivatives = true,
        frames = ["left_sole_link", "right_sole_link"],
        surface_contacts = ["left_sole_link", "right_sole_link"]
    );
}

macro_rules! bench_contacts {
    ($c:expr, $m:ident, $label:expr) => {{
        let v = states::<{ $m::NV }>();
        let q = states::<{ $m::NQ }>();
        let s: Vec<_> = q
            .iter()
            .zip(&v)
            .map(|(q, v)| {
                let mut q = q[0];
                let n = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
                q[3..7].iter_mut().for_each(|x| *x /= n);
                (q, v[1], v[2])
            })
            .collect();
        let all = [true; $m::NFRAMES];
        let mut g = $c.benchmark_group($label);
        let mut i = 0;
        let mut pick = move || {
            i = (i + 1) % s.len();
            s[i]
        };
        g.bench_function("contact_dynamics", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::contact_dynamics(black_box(&q), black_box(&v), black_box(&tau), black_box(&all))
            })
        });
        g.bench_function("impulse_dynamics", |b| {
            b.iter(|| {
                let (q, v, _) = pick();
                $m::impulse_dynamics(black_box(&q), black_box(&v), black_box(&all), black_box(0.5))
            })
        });
        g.bench_function("contact_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::contact_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&tau), black_box(&all))
            })
        });
        g.bench_function("impulse_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, _) = pick();
                $m::impulse_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&all), black_box(0.5))
            })
        });
        // The pieces they are built on, to read the figures by.
        g.bench_function("mass_matrix_inverse", |b| b.iter(|| $m::mass_matrix_inverse(black_box(&pick().0))));
        g.bench_function("forward_dynamics", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::forward_dynamics(black_box(&q), black_box(&v), black_box(&tau))
            })
        });
        let wrenches = [[1.0; 6]; $m::NFRAMES];
        g.bench_function("inverse_dynamics_external_derivatives", |b| {
            b.iter(|| {
                let (q, v, a) = pick();
                $m::inverse_dynamics_external_derivatives(
                    black_box(&q),
                    black_box(&v),
                    black_box(&a),
                    black_box(&wrenches),
                )
            })
        });
        // The unconstrained derivatives (Pinocchio's computeRNEADerivatives at zero
        // acceleration, computeABADerivatives).
        g.bench_function("inverse_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, _) = pick();
                $m::inverse_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&[0.0; $m::NV]))
            })
        });
        g.bench_function("forward_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::forward_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&tau))
            })
        });
        g.bench_function("frame_acceleration_derivatives", |b| {
            b.iter(|| {
                let (q, v, a) = pick();
                $m::frame_acceleration_derivatives(black_box(&q), black_box(&v), black_box(&a))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_contacts!(c, solo, "solo12_floating");
    bench_contacts!(c, talos, "talos_floating");
}

criterion_group!(benches, bench);
criterion_main!(benches);
