//! Batches of states (`lanes = 4 | 8`) against the scalar functions, per state.
//! Run with `RUSTFLAGS="-C target-cpu=native" cargo bench -p generated-demo --bench batch`;
//! criterion's throughput is states per second, and the time per state is the time per call
//! divided by the lanes.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

macro_rules! modules {
    ($($m:ident: $($option:tt)*;)*) => {
        $(
            #[allow(dead_code)]
            mod $m {
                dyngen_macros::dynamics!($($option)*);
            }
        )*
    };
}

modules! {
    ur5_4: "../robots/ur5.urdf", identification = false, lanes = 4;
    ur5_8: "../robots/ur5.urdf", identification = false, lanes = 8;
    ur5_f32: "../robots/ur5.urdf", identification = false, scalar = "f32", lanes = 8;
    panda_4: "../robots/panda.urdf", tip = "panda_hand", identification = false, lanes = 4;
    panda_8: "../robots/panda.urdf", tip = "panda_hand", identification = false, lanes = 8;
    panda_f32: "../robots/panda.urdf", tip = "panda_hand", identification = false, scalar = "f32", lanes = 8;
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

/// One group per robot and function: the scalar function over `L` states, then the batch.
macro_rules! bench_pair {
    ($c:expr, $label:expr, $real:ty, $scalar:ident, $batch:ident, $lanes:expr) => {{
        const N: usize = $scalar::DOF;
        const L: usize = $lanes;
        let s = states::<$real, N, L>(|v| v as $real);
        let lane = |x: &[[$real; L]; N], l: usize| -> [$real; N] { std::array::from_fn(|j| x[j][l]) };
        let mut g = $c.benchmark_group(format!("{}/{}", $label, stringify!($real)));
        g.throughput(Throughput::Elements(L as u64));
        let mut i = 0;
        let mut pick = move || {
            i = (i + 1) % s.len();
            s[i]
        };
        g.bench_function(format!("inverse_dynamics/scalar x{L}"), |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                let out: [[$real; N]; L] = std::array::from_fn(|l| {
                    $scalar::inverse_dynamics(
                        black_box(&lane(&q, l)),
                        black_box(&lane(&qd, l)),
                        black_box(&lane(&qdd, l)),
                    )
                });
                out
            })
        });
        g.bench_function(format!("inverse_dynamics/lanes {L}"), |b| {
            b.iter(|| {
                let [q, qd, qdd] = pick();
                $batch::batch::inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))
            })
        });
        g.bench_function(format!("mass_matrix/scalar x{L}"), |b| {
            b.iter(|| {
                let q = pick()[0];
                let out: [[[$real; N]; N]; L] = std::array::from_fn(|l| $scalar::mass_matrix(black_box(&lane(&q, l))));
                out
            })
        });
        g.bench_function(format!("mass_matrix/lanes {L}"), |b| {
            b.iter(|| $batch::batch::mass_matrix(black_box(&pick()[0])))
        });
        g.bench_function(format!("forward_dynamics/scalar x{L}"), |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                let out: [[$real; N]; L] = std::array::from_fn(|l| {
                    $scalar::forward_dynamics(
                        black_box(&lane(&q, l)),
                        black_box(&lane(&qd, l)),
                        black_box(&lane(&tau, l)),
                    )
                });
                out
            })
        });
        g.bench_function(format!("forward_dynamics/lanes {L}"), |b| {
            b.iter(|| {
                let [q, qd, tau] = pick();
                $batch::batch::forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau))
            })
        });
        g.finish();
    }};
}

fn bench(c: &mut Criterion) {
    bench_pair!(c, "ur5", f64, ur5_4, ur5_4, 4);
    bench_pair!(c, "ur5", f64, ur5_8, ur5_8, 8);
    bench_pair!(c, "ur5", f32, ur5_f32, ur5_f32, 8);
    bench_pair!(c, "panda", f64, panda_4, panda_4, 4);
    bench_pair!(c, "panda", f64, panda_8, panda_8, 8);
    bench_pair!(c, "panda", f32, panda_f32, panda_f32, 8);
}

criterion_group!(benches, bench);
criterion_main!(benches);
