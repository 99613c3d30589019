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
    ur5_4: ("../robots/ur5.urdf", snap_tolerance = 1e-9, lanes = 4);
    ur5_8: ("../robots/ur5.urdf", snap_tolerance = 1e-9, lanes = 8);
    ur5_f32: ("../robots/ur5.urdf", snap_tolerance = 1e-9, scalar = "f32", lanes = 8);
    panda_4: ("../robots/panda.urdf", tip = "panda_hand", lanes = 4);
    panda_8: ("../robots/panda.urdf", tip = "panda_hand", lanes = 8);
    panda_f32: ("../robots/panda.urdf", tip = "panda_hand", scalar = "f32", lanes = 8);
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

/// One output, the scalar function on one state then the batch function on `L`: criterion's
/// throughput (states per second) compares them per state. `args` is how many of `(q, qd, x)`
/// the function takes, `x` being `qdd` or `tau`.
macro_rules! bench_one {
    ($g:expr, $m:ident, $one:expr, $many:expr, $lanes:expr, $f:ident, 1) => {
        bench_one!(@ $g, $m, $one, $many, $lanes, $f, |[q, _, _]| (&q));
    };
    ($g:expr, $m:ident, $one:expr, $many:expr, $lanes:expr, $f:ident, 2) => {
        bench_one!(@ $g, $m, $one, $many, $lanes, $f, |[q, qd, _]| (&q, &qd));
    };
    ($g:expr, $m:ident, $one:expr, $many:expr, $lanes:expr, $f:ident, 3) => {
        bench_one!(@ $g, $m, $one, $many, $lanes, $f, |[q, qd, x]| (&q, &qd, &x));
    };
    (@ $g:expr, $m:ident, $one:expr, $many:expr, $lanes:expr, $f:ident, |$pat:pat_param| ($($a:expr),*)) => {{
        $g.throughput(Throughput::Elements(1));
        $g.bench_function(concat!(stringify!($f), "/scalar"), |b| {
            b.iter(|| {
                let $pat = $one();
                $m::$f($(black_box($a)),*)
            })
        });
        $g.throughput(Throughput::Elements($lanes as u64));
        $g.bench_function(concat!(stringify!($f), "/batch"), |b| {
            b.iter(|| {
                let $pat = $many();
                $m::batch::$f($(black_box($a)),*)
            })
        });
    }};
}

/// Every output of a module that takes only the state, scalar and batch, per state.
macro_rules! bench_pair {
    ($c:expr, $label:expr, $real:ty, $m:ident, $lanes:expr, [$($f:ident: $n:tt),* $(,)?]) => {{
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
        $(bench_one!(g, $m, one, many, L, $f, $n);)*
        g.finish();
    }};
}

/// The outputs every module has.
macro_rules! bench_all {
    ($c:expr, $label:expr, $real:ty, $m:ident, $lanes:expr) => {
        bench_pair!($c, $label, $real, $m, $lanes, [
            inverse_dynamics: 3, mass_matrix: 1, forward_dynamics: 3, gravity: 1, coriolis: 2,
            coriolis_matrix: 2, christoffel: 1, kinetic_energy: 2, jacobian: 1, end_effector_pose: 1,
            mass_matrix_inverse: 1, inverse_dynamics_derivatives: 3, forward_dynamics_derivatives: 3,
            regressor: 3, base_regressor: 3,
        ])
    };
}

fn bench(c: &mut Criterion) {
    bench_all!(c, "ur5", f64, ur5_4, 4);
    bench_all!(c, "ur5", f64, ur5_8, 8);
    bench_all!(c, "ur5", f32, ur5_f32, 8);
    bench_all!(c, "panda", f64, panda_4, 4);
    bench_all!(c, "panda", f64, panda_8, 8);
    bench_all!(c, "panda", f32, panda_f32, 8);
}

criterion_group!(benches, bench);
criterion_main!(benches);
