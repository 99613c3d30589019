//! The derivatives' checks (`tests/tests/robots/derivatives.rs`, `chains.rs`): central finite
//! differences of the emitted functions themselves, on random states.

/// Central differences of `f` at `x` along each coordinate: `[i][j] = d f_i / d x_j`.
pub fn central<const N: usize, const M: usize>(
    x: &[f64; N],
    h: f64,
    f: impl Fn(&[f64; N]) -> [f64; M],
) -> Vec<Vec<f64>> {
    let mut out = vec![vec![0.0; N]; M];
    for j in 0..N {
        let (mut up, mut down) = (*x, *x);
        up[j] += h;
        down[j] -= h;
        let (a, b) = (f(&up), f(&down));
        for i in 0..M {
            out[i][j] = (a[i] - b[i]) / (2.0 * h);
        }
    }
    out
}

/// `|a - b|_F / max(|b|_F, 1)` of two matrices given by rows.
pub fn matrix_err<R: AsRef<[f64]>, S: AsRef<[f64]>>(a: &[R], b: &[S]) -> f64 {
    let a: Vec<f64> = a.iter().flat_map(|r| r.as_ref().to_vec()).collect();
    let b: Vec<f64> = b.iter().flat_map(|r| r.as_ref().to_vec()).collect();
    crate::rel_err(&a, &b, 1.0)
}

/// Checks a module's derivatives on `$states` random states of `$robot`, against central
/// differences of its own `inverse_dynamics`, `forward_dynamics` and
/// `semi_implicit_euler_step` (relative error 1e-6), `mass_matrix_inverse` against
/// `mass_matrix` (`D^-1 D = I`, exactly symmetric), and `dqdd/dtau = D^-1`. Velocities stay
/// away from 0, where Coulomb friction jumps.
#[macro_export]
macro_rules! check_derivatives {
    ($m:ident, $robot:expr, $states:expr) => {{
        use $crate::derivatives::{central, matrix_err};
        const N: usize = $m::DOF;
        let r = $robot;
        let mut rng = $crate::Rng::new(0xd1ff ^ N as u64);
        const H: f64 = 1e-6;
        const BOUND: f64 = 1e-6;
        let mut worst = [0.0f64; 6];
        for _ in 0..$states {
            let q: [f64; N] = rng.positions(&r).try_into().unwrap();
            let qd: [f64; N] = ::std::array::from_fn(|_| {
                let v = rng.uniform(0.05, 2.0);
                if rng.uniform(0.0, 1.0) < 0.5 { -v } else { v }
            });
            let qdd: [f64; N] = rng.vec(N, -3.0, 3.0).try_into().unwrap();
            let tau: [f64; N] = rng.vec(N, -20.0, 20.0).try_into().unwrap();

            let (dq, dqd) = $m::inverse_dynamics_derivatives(&q, &qd, &qdd);
            let fq = central(&q, H, |x| $m::inverse_dynamics(x, &qd, &qdd));
            let fqd = central(&qd, H, |x| $m::inverse_dynamics(&q, x, &qdd));
            let errs = [matrix_err(&dq, &fq), matrix_err(&dqd, &fqd)];
            worst[0] = worst[0].max(errs[0]);
            worst[1] = worst[1].max(errs[1]);
            assert!(matrix_err(&dq, &fq) < BOUND, "dtau/dq at {q:?}: {dq:?} vs {fq:?}");
            assert!(matrix_err(&dqd, &fqd) < BOUND, "dtau/dqd at {q:?}: {dqd:?} vs {fqd:?}");

            let minv = $m::mass_matrix_inverse(&q);
            let d = $m::mass_matrix(&q);
            let product: Vec<Vec<f64>> =
                (0..N).map(|i| (0..N).map(|j| (0..N).map(|k| minv[i][k] * d[k][j]).sum()).collect()).collect();
            let eye: Vec<Vec<f64>> = (0..N).map(|i| (0..N).map(|j| f64::from(u8::from(i == j))).collect()).collect();
            assert!(matrix_err(&product, &eye) < 1e-9, "D^-1 D = I at {q:?}: {product:?}");
            for i in 0..N {
                for j in 0..N {
                    assert_eq!(minv[i][j].to_bits(), minv[j][i].to_bits(), "D^-1 symmetric");
                }
            }

            let (aq, aqd, atau) = $m::forward_dynamics_derivatives(&q, &qd, &tau);
            let fq = central(&q, H, |x| $m::forward_dynamics(x, &qd, &tau));
            let fqd = central(&qd, H, |x| $m::forward_dynamics(&q, x, &tau));
            let ftau = central(&tau, H, |x| $m::forward_dynamics(&q, &qd, x));
            worst[2] = worst[2].max(matrix_err(&aq, &fq));
            worst[3] = worst[3].max(matrix_err(&aqd, &fqd));
            assert!(matrix_err(&aq, &fq) < BOUND, "dqdd/dq at {q:?}: {aq:?} vs {fq:?}");
            assert!(matrix_err(&aqd, &fqd) < BOUND, "dqdd/dqd at {q:?}: {aqd:?} vs {fqd:?}");
            assert!(matrix_err(&atau, &ftau) < BOUND, "dqdd/dtau at {q:?}: {atau:?} vs {ftau:?}");
            assert!(matrix_err(&atau, &minv) < 1e-12, "dqdd/dtau is D^-1");

            let dt = 1e-3;
            let (a, b) = $m::semi_implicit_euler_jacobians(&q, &qd, &tau, dt);
            let x: Vec<f64> = q.iter().chain(&qd).copied().collect();
            let step = |x: &[f64]| -> Vec<f64> {
                let (q1, qd1) = $m::semi_implicit_euler_step(
                    &::std::array::from_fn(|i| x[i]),
                    &::std::array::from_fn(|i| x[N + i]),
                    &tau,
                    dt,
                );
                q1.iter().chain(&qd1).copied().collect()
            };
            let fa: Vec<Vec<f64>> = {
                let mut cols = vec![vec![0.0; 2 * N]; 2 * N];
                for j in 0..2 * N {
                    let (mut up, mut down) = (x.clone(), x.clone());
                    up[j] += H;
                    down[j] -= H;
                    let (u, v) = (step(&up), step(&down));
                    for i in 0..2 * N {
                        cols[i][j] = (u[i] - v[i]) / (2.0 * H);
                    }
                }
                cols
            };
            assert!(matrix_err(&a, &fa) < BOUND, "A at {q:?}: {a:?} vs {fa:?}");
            let fb = central(&tau, H, |t| {
                let (q1, qd1) = $m::semi_implicit_euler_step(&q, &qd, t, dt);
                let mut out = [0.0; 2 * N];
                out[..N].copy_from_slice(&q1);
                out[N..].copy_from_slice(&qd1);
                out
            });
            assert!(matrix_err(&b, &fb) < BOUND, "B at {q:?}: {b:?} vs {fb:?}");
            worst[4] = worst[4].max(matrix_err(&a, &fa));
            worst[5] = worst[5].max(matrix_err(&b, &fb));
        }
        eprintln!(
            "{}: worst relative difference from central differences: dtau/dq {:.0e}, dtau/dqd {:.0e}, dqdd/dq {:.0e}, dqdd/dqd {:.0e}, A {:.0e}, B {:.0e}",
            stringify!($m), worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
        );
        assert!(worst[0] > 0.0 && worst[2] > 0.0, "the comparison ran");
    }};
}
