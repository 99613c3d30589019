//! Time per call of every emitted function, on random states.
//! Run with `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

mod common;
use common::states;

#[allow(dead_code, deprecated)] // deprecated: the file relaxes its consistency checks
mod puma {
    dyngen_macros::dynamics!("../robots/puma560.toml");
}
#[allow(dead_code)]
mod ur5 {
    dyngen_macros::dynamics!("../robots/ur5.urdf", snap_tolerance = 1e-9);
}
#[allow(dead_code)]
mod panda {
    dyngen_macros::dynamics!("../robots/panda.urdf", tip = "panda_hand");
}
#[allow(dead_code)]
mod stanford {
    include!(concat!(env!("OUT_DIR"), "/stanford.rs"));
}

macro_rules! bench_robot {
    ($c:expr, $m:ident, $label:expr) => {{
        let s = states::<{ $m::DOF }>();
        let mut g = $c.benchmark_group($label);
        let mut i = 0;
        let mut pick = move || {
            i = (i + 1) % s.len();
            s[i]
        };
        g.bench_function("mass_matrix", |b| b.iter(|| $m::mass_matrix(black_box(&pick()[0]))));
        g.bench_function("christoffel", |b| b.iter(|| $m::christoffel(black_box(&pick()[0]))));
        g.bench_function("coriolis_matrix", |b| {
            b.iter(|| {
                let [q, qd, _] = pick();
                $m::coriolis_matrix(black_box(&q), black_box(&qd))
            })
        });
        g.bench_function("coriolis", |b| {
            b.iter(|| {
                let [q, qd, _] = pick();
                $m::coriolis(black_box(&q), black_box(&qd))
            })
        });
        g.bench_function("gravity", |b| b.iter(|| $m::gravity(black_box(&pick()[0]))));
        g.bench_function("friction", |b| b.iter(|| $m::friction(black_box(&pick()[1]))));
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
        g.bench_function("kinetic_energy", |b| {
            b.iter(|| {
                let [q, qd, _] = pick();
                $m::kinetic_energy(black_box(&q), black_box(&qd))
            })
        });
        g.bench_function("potential_energy", |b| b.iter(|| $m::potential_energy(black_box(&pick()[0]))));
        g.bench_function("end_effector_pose", |b| b.iter(|| $m::end_effector_pose(black_box(&pick()[0]))));
        g.bench_function("jacobian", |b| b.iter(|| $m::jacobian(black_box(&pick()[0]))));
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
        g.bench_function("mass_matrix_inverse", |b| b.iter(|| $m::mass_matrix_inverse(black_box(&pick()[0]))));
        g.bench_function("semi_implicit_euler_jacobians", |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                $m::semi_implicit_euler_jacobians(black_box(&q), black_box(&qd), black_box(&tau), 1e-3)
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
        let p = $m::PARAMS;
        g.bench_function("base_parameters", |b| b.iter(|| $m::base_parameters(black_box(&p))));
        g.bench_function("inverse_dynamics_with", |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $m::inverse_dynamics_with(black_box(&p), black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("mass_matrix_with", |b| b.iter(|| $m::mass_matrix_with(black_box(&p), black_box(&pick()[0]))));
        g.bench_function("gravity_with", |b| b.iter(|| $m::gravity_with(black_box(&p), black_box(&pick()[0]))));
        g.bench_function("forward_dynamics_with", |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                $m::forward_dynamics_with(black_box(&p), black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_robot!(c, puma, "puma560");
    bench_robot!(c, stanford, "stanford");
    bench_robot!(c, ur5, "ur5");
    bench_robot!(c, panda, "panda");
}

criterion_group!(benches, bench);
criterion_main!(benches);
