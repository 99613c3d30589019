//! Batches of states (`lanes = 4 | 8`) against the scalar functions, per state.
//! Run with `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo --bench batch`;
//! criterion's throughput is states per second, and the time per state is the time per call
//! divided by the lanes.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

macro_rules! modules {
    ($($m:ident: ($($option:tt)*);)*) => {
        $(
            #[allow(dead_code)]
            mod $m {
                dyngen_macros::dynamics!($($option)*);
            }
        )*
    };
}

modules! {
    ur5_4: ("../robots/ur5.urdf", snap_tolerance = 1e-9, identification = false, lanes = 4);
    ur5_8: ("../robots/ur5.urdf", snap_tolerance = 1e-9, identification = false, lanes = 8);
    ur5_f32: ("../robots/ur5.urdf", snap_tolerance = 1e-9, identification = false, scalar = "f32", lanes = 8);
    panda_4: ("../robots/panda.urdf", tip = "panda_hand", identification = false, lanes = 4);
    panda_8: ("../robots/panda.urdf", tip = "panda_hand", identification = false, lanes = 8);
    panda_f32: ("../robots/panda.urdf", tip = "panda_hand", identification = false, scalar = "f32", lanes = 8);
}

/// 64 pseudo-random values in [-2, 2) of any shape of f64 or f32 arrays.
fn random<T: Copy>(x: &mut u64, from: impl Fn(f64) -> T) -> T {
    *x ^= *x << 13;
    *x ^= *x >> 7;
    *x ^= *x << 17;
    from((*x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0)
}

/// Sets of `(q, qd, qdd or tau)`, in the scalar layout and in lanes.
fn states<T: Copy + Default, const N: usize, const L: usize>(from: impl Fn(f64) -> T + Copy) -> Vec<[[[T; L]; N]; 3]> {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    (0..64).map(|_| [(); 3].map(|_| std::array::from_fn(|_| std::array::from_fn(|_| random(&mut x, from))))).collect()
}

/// The scalar function on one state, then the batch function on `L`: criterion's throughput
/// (states per second) compares them per state.
macro_rules! bench_pair {
    ($c:expr, $label:expr, $real:ty, $m:ident, $lanes:expr) => {{
        const N: usize = $m::DOF;
        const L: usize = $lanes;
        let batches = states::<$real, N, L>(|v| v as $real);
        let singles: Vec<[[$real; N]; 3]> =
            batches.iter().flat_map(|b| (0..L).map(move |l| b.map(|x| std::array::from_fn(|j| x[j][l])))).collect();
        let mut g = $c.benchmark_group(format!("{}/{} lanes {}", $label, stringify!($real), L));
        let (mut i, mut k) = (0, 0);
        let mut one = move || {
            i = (i + 1) % singles.len();
            singles[i]
        };
        let mut many = move || {
            k = (k + 1) % batches.len();
            batches[k]
        };
        g.throughput(Throughput::Elements(1));
        g.bench_function("inverse_dynamics/scalar", |b| {
            b.iter(|| {
                let [q, qd, qdd] = one();
                $m::inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("mass_matrix/scalar", |b| b.iter(|| $m::mass_matrix(black_box(&one()[0]))));
        g.bench_function("forward_dynamics/scalar", |b| {
            b.iter(|| {
                let [q, qd, tau] = one();
                $m::forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.throughput(Throughput::Elements(L as u64));
        g.bench_function("inverse_dynamics/batch", |b| {
            b.iter(|| {
                let [q, qd, qdd] = many();
                $m::batch::inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function("mass_matrix/batch", |b| b.iter(|| $m::batch::mass_matrix(black_box(&many()[0]))));
        g.bench_function("forward_dynamics/batch", |b| {
            b.iter(|| {
                let [q, qd, tau] = many();
                $m::batch::forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_pair!(c, "ur5", f64, ur5_4, 4);
    bench_pair!(c, "ur5", f64, ur5_8, 8);
    bench_pair!(c, "ur5", f32, ur5_f32, 8);
    bench_pair!(c, "panda", f64, panda_4, 4);
    bench_pair!(c, "panda", f64, panda_8, 8);
    bench_pair!(c, "panda", f32, panda_f32, 8);
}

criterion_group!(benches, bench);
criterion_main!(benches);
