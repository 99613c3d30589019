//! Time per call on two fixed-base trees, for the side-by-side comparison with Pinocchio
//! (bench/pinocchio/run.sh, which first copies the Talos URDF into target/pinocchio-bench/):
//! the Allegro hand (four fingers, 16 joints) and the Talos humanoid (talos_reduced, 32 joints).
//! Run with `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo --features tree-bench --bench trees`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

mod common;
use common::states;

#[allow(dead_code)]
mod allegro {
    // As in tests/tests/trees.rs: exactly the file's values, the hand's tiny inertias accepted.
    dyngen_macros::dynamics!(
        "../tests/robots/allegro_right_hand.urdf",
        physical_consistency = "warn",
        snap_tolerance = 0.0
    );
}
#[allow(dead_code)]
mod talos {
    // The Talos writes pi/2 to 11 digits: snapped, as measured before snapping warned.
    dyngen_macros::dynamics!("../target/pinocchio-bench/talos_reduced.urdf", snap_tolerance = 1e-9);
}

macro_rules! bench_tree {
    ($c:expr, $m:ident, $label:expr) => {{
        let s = states::<{ $m::DOF }>();
        let mut g = $c.benchmark_group($label);
        let mut i = 0;
        let mut pick = move || {
            i = (i + 1) % s.len();
            s[i]
        };
        g.bench_function("mass_matrix", |b| b.iter(|| $m::mass_matrix(black_box(&pick()[0]))));
        g.bench_function("gravity", |b| b.iter(|| $m::gravity(black_box(&pick()[0]))));
        g.bench_function("coriolis_matrix", |b| {
            b.iter(|| {
                let [q, qd, _] = pick();
                $m::coriolis_matrix(black_box(&q), black_box(&qd))
            })
        });
        g.bench_function("inverse_dynamics", |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $m::inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("forward_dynamics", |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                $m::forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.bench_function("mass_matrix_inverse", |b| b.iter(|| $m::mass_matrix_inverse(black_box(&pick()[0]))));
        g.bench_function("inverse_dynamics_derivatives", |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $m::inverse_dynamics_derivatives(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("forward_dynamics_derivatives", |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                $m::forward_dynamics_derivatives(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.bench_function("regressor", |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $m::regressor(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("base_regressor", |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $m::base_regressor(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_tree!(c, allegro, "allegro");
    bench_tree!(c, talos, "talos");
}

criterion_group!(benches, bench);
criterion_main!(benches);
