//! Time per call on floating bases: the quadruped solo12 (tests/robots) and the Talos humanoid
//! (talos_reduced, 32 joints, which bench/pinocchio/run.sh copies into target/pinocchio-bench/)
//! on Pinocchio's free flyer. Run with
//! `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo --features tree-bench --bench floating`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

mod common;
use common::states;

#[allow(dead_code)]
mod solo {
    dyngen_macros::dynamics!("../tests/robots/solo12.urdf", floating_base = true);
}
#[allow(dead_code)]
mod talos {
    dyngen_macros::dynamics!(
        "../target/pinocchio-bench/talos_reduced.urdf",
        snap_tolerance = 1e-9,
        floating_base = true
    );
}

/// The same Talos without its joints' `<dynamics damping friction>`: Pinocchio's `rnea` and
/// `aba` leave friction out, so that these are the like-for-like figures (`talos` computes
/// b(qd) too: viscous and Coulomb friction on 20 of its 32 joints, the legs having none).
#[allow(dead_code)]
mod talos_frictionless {
    dyngen_macros::dynamics!(
        "../target/pinocchio-bench/talos_reduced.urdf",
        snap_tolerance = 1e-9,
        floating_base = true,
        friction = false,
        identification = false,
        derivatives = false
    );
}

/// The states with q's quaternion made unit (q is NQ long: the velocity draws, one longer).
macro_rules! floating_states {
    ($m:ident) => {{
        let v = states::<{ $m::NV }>();
        let q = states::<{ $m::NQ }>();
        q.iter()
            .zip(&v)
            .map(|(q, v)| {
                let mut q = q[0];
                let n = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
                q[3..7].iter_mut().for_each(|x| *x /= n);
                (q, v[1], v[2])
            })
            .collect::<Vec<_>>()
    }};
}

macro_rules! bench_floating {
    ($c:expr, $m:ident, $label:expr) => {{
        let s = floating_states!($m);
        let mut g = $c.benchmark_group($label);
        let mut i = 0;
        let mut pick = move || {
            i = (i + 1) % s.len();
            s[i]
        };
        g.bench_function("mass_matrix", |b| b.iter(|| $m::mass_matrix(black_box(&pick().0))));
        g.bench_function("gravity", |b| b.iter(|| $m::gravity(black_box(&pick().0))));
        g.bench_function("inverse_dynamics", |b| {
            b.iter(|| {
                let (q, v, a) = pick();
                $m::inverse_dynamics(black_box(&q), black_box(&v), black_box(&a))
            })
        });
        g.bench_function("forward_dynamics", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::forward_dynamics(black_box(&q), black_box(&v), black_box(&tau))
            })
        });
        g.bench_function("coriolis_matrix", |b| {
            b.iter(|| {
                let (q, v, _) = pick();
                $m::coriolis_matrix(black_box(&q), black_box(&v))
            })
        });
        g.bench_function("mass_matrix_inverse", |b| b.iter(|| $m::mass_matrix_inverse(black_box(&pick().0))));
        g.bench_function("inverse_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, a) = pick();
                $m::inverse_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&a))
            })
        });
        g.bench_function("forward_dynamics_derivatives", |b| {
            b.iter(|| {
                let (q, v, tau) = pick();
                $m::forward_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&tau))
            })
        });
        g.bench_function("centroidal_momentum_matrix", |b| {
            b.iter(|| $m::centroidal_momentum_matrix(black_box(&pick().0)))
        });
        g.bench_function("regressor", |b| {
            b.iter(|| {
                let (q, v, a) = pick();
                $m::regressor(black_box(&q), black_box(&v), black_box(&a))
            })
        });
        g.bench_function("integrate", |b| {
            b.iter(|| {
                let (q, v, _) = pick();
                $m::integrate(black_box(&q), black_box(&v), black_box(1e-3))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_floating!(c, solo, "solo12_floating");
    bench_floating!(c, talos, "talos_floating");
    let s = floating_states!(talos_frictionless);
    let mut g = c.benchmark_group("talos_floating_frictionless");
    let mut i = 0;
    let mut pick = move || {
        i = (i + 1) % s.len();
        s[i]
    };
    g.bench_function("inverse_dynamics", |b| {
        b.iter(|| {
            let (q, v, a) = pick();
            talos_frictionless::inverse_dynamics(black_box(&q), black_box(&v), black_box(&a))
        })
    });
    g.bench_function("forward_dynamics", |b| {
        b.iter(|| {
            let (q, v, tau) = pick();
            talos_frictionless::forward_dynamics(black_box(&q), black_box(&v), black_box(&tau))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
