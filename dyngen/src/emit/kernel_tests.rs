//! The tests of `kernel.rs` with its std half (`kernel_std.rs`, here at the top level) and
//! with its core-only half (`kernel_core.rs`, in [`core_only`]), compiled as they are emitted,
//! so that what is tested is what users run.

include!("kernel.rs");
include!("kernel_std.rs");

/// Magnitudes from small angles to the fast path's limit and past it.
fn samples() -> impl Iterator<Item = f64> {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    (0..400_000).map(move |i| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let u = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
        u * [1e-9, 0.7, 4.0, 100.0, 1e4, 1e6, 3e6][i % 7]
    })
}

#[test]
fn sin_cos_is_within_an_ulp_of_std() {
    let xs: Vec<f64> = samples().collect();
    for chunk in xs.chunks_exact(7) {
        let batch: [f64; 7] = chunk.try_into().expect("whole chunks");
        for (x, (s, c)) in batch.iter().zip(sin_cos(batch)) {
            let (s0, c0) = x.sin_cos();
            // One ulp of 1 bounds the absolute error; the reduction adds about |x| 1e-27.
            assert!(
                (s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON,
                "x = {x:e}: ({s}, {c}) vs ({s0}, {c0})"
            );
        }
    }
}

#[test]
fn sin_cos_edges() {
    // Quadrant boundaries, signed zeros, the limit, and non-finite inputs.
    let pio2 = std::f64::consts::FRAC_PI_2;
    for k in -8..=8 {
        for d in [-1e-12, 0.0, 1e-12] {
            let x = k as f64 * pio2 + d;
            let [(s, c)] = sin_cos([x]);
            let (s0, c0) = x.sin_cos();
            assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x}");
        }
    }
    assert_eq!(sin_cos([0.0]), [(0.0, 1.0)]);
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let [(s, c)] = sin_cos([x]);
        assert!(s.is_nan() && c.is_nan(), "{x}");
        let [(s, c), _] = sin_cos([0.5, x]);
        assert_eq!((s, c), 0.5f64.sin_cos(), "a non-finite neighbour sends the batch to std");
    }
    for x in [1e6, -1e6, 1e6 + 1.0, 1e300] {
        let [(s, c)] = sin_cos([x]);
        let (s0, c0) = x.sin_cos();
        assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x}");
    }
}

#[test]
fn fma_is_a_multiply_add() {
    assert_eq!(fma(3.0, 4.0, 5.0), 17.0);
    assert_eq!(fma(-0.5, 2.0, 1.0), 0.0);
}

/// The core-only kernel of `std = false` modules.
mod core_only {
    include!("kernel.rs");
    include!("kernel_core.rs");
    include!("kernel_tanh.rs");

    fn tanh(x: f64) -> f64 {
        tanh_f64(x)
    }

    /// The core-only tanh (`kernel_tanh.rs`) against std's.
    #[test]
    fn tanh_is_within_a_few_ulps_of_std() {
        let mut worst = 0.0f64;
        for x in super::samples().chain([0.0, -0.0, 1e-300, 0.3465, 0.3466, 0.5, 1.0, 21.99, 22.0, 50.0, 1e300]) {
            for x in [x, -x] {
                let (t, t0) = (tanh(x), x.tanh());
                let ulps = (t - t0).abs() / (t0.abs().max(f64::MIN_POSITIVE) * f64::EPSILON);
                worst = worst.max(ulps);
                assert!(ulps <= 4.0, "x = {x:e}: {t} vs std's {t0} ({ulps} ulps)");
                assert_eq!(t.is_sign_negative(), t0.is_sign_negative(), "the sign of tanh({x:e})");
            }
        }
        eprintln!("core tanh: worst {worst} ulps of std's");
        assert!(tanh(f64::NAN).is_nan());
        assert_eq!((tanh(f64::INFINITY), tanh(f64::NEG_INFINITY)), (1.0, -1.0));
    }

    /// The std kernel's samples, and angles up to 1e10 rad: within an ulp of std.
    #[test]
    fn sin_cos_is_within_an_ulp_of_std() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut worst = 0.0f64;
        for i in 0..400_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let u = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            let v = u * [1e-9, 0.7, 4.0, 1e4, 1e6, 3e6, 1e8, 1e10][i % 8];
            let [(s, c)] = sin_cos([v]);
            let (s0, c0) = v.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
            assert!(
                (s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON,
                "x = {v:e}: ({s}, {c}) vs ({s0}, {c0})"
            );
        }
        assert!(worst > 0.0, "the comparison ran");
    }

    /// Multiples of pi/2 (where the reduction cancels most), the switch at 1e6, non-finite
    /// inputs, and a mixed batch.
    #[test]
    fn sin_cos_edges() {
        let pio2 = std::f64::consts::FRAC_PI_2;
        for k in [1.0, 3.0, 1e5, 7e5, 6.4e6, 1e9, 6e9] {
            for d in [-1e-9, 0.0, 1e-9] {
                let x = k * pio2 + d;
                let [(s, c)] = sin_cos([x]);
                let (s0, c0) = x.sin_cos();
                assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x:e}");
            }
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let [(s, c), (s1, c1)] = sin_cos([0.5, x]);
            assert!(s.is_finite() && c.is_finite(), "the finite neighbour of {x}");
            assert!((s - 0.5f64.sin()).abs() <= f64::EPSILON && (c - 0.5f64.cos()).abs() <= f64::EPSILON);
            assert!(s1.is_nan() && c1.is_nan(), "{x}");
        }
        assert_eq!(fma(3.0, 4.0, 5.0), 17.0);
    }
}

/// f32 angles: magnitudes across the fast path (to 6000 rad) and past it, up to `limit`.
fn samples_f32(limit: f32) -> impl Iterator<Item = f32> {
    let mut x: u64 = 0xd1b5_4a32_d192_ed03;
    (0..400_000).map(move |i| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let u = (x >> 40) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0;
        u * [1e-6, 0.7, 4.0, 100.0, 1e3, 6e3, 1e5, limit][i % 8]
    })
}

/// The worst absolute difference from `f32::sin_cos` over `xs`, asserting one ulp of 1
/// (`f32::EPSILON`), the f64 kernel's bound in single precision.
fn check_f32(xs: impl Iterator<Item = f32>, sin_cos: impl Fn(f32) -> (f32, f32)) -> f32 {
    let mut worst = 0.0f32;
    for x in xs {
        let (s, c) = sin_cos(x);
        let (s0, c0) = x.sin_cos();
        let err = (s - s0).abs().max((c - c0).abs());
        assert!(err <= f32::EPSILON, "x = {x:e}: ({s}, {c}) vs ({s0}, {c0})");
        worst = worst.max(err);
    }
    worst
}

/// The f32 kernel of `scalar = "f32"` modules, with its std half.
mod f32_std {
    include!("kernel_f32.rs");
    include!("kernel_f32_std.rs");

    #[test]
    fn sin_cos_is_within_an_ulp_of_one_of_std() {
        let worst = super::check_f32(super::samples_f32(1e7), |x| sin_cos([x])[0]);
        assert!(worst > 0.0, "the comparison ran");
        eprintln!("f32 std kernel: worst difference {worst:e} (f32::EPSILON {:e})", f32::EPSILON);
        // Small angles need no reduction: relative accuracy there.
        for x in [1e-30f32, 1e-10, 1e-5, 0.1, 0.78] {
            let [(s, c)] = sin_cos([x]);
            assert!((s - x.sin()).abs() <= x.sin() * f32::EPSILON && (c - x.cos()).abs() <= f32::EPSILON, "{x}");
        }
    }

    #[test]
    fn sin_cos_edges() {
        let pio2 = std::f32::consts::FRAC_PI_2;
        for k in -3800..=3800 {
            let x = k as f32 * pio2;
            for x in [x, f32::from_bits(x.to_bits() + 1), f32::from_bits(x.to_bits().saturating_sub(1))] {
                super::check_f32([x].into_iter(), |x| sin_cos([x])[0]);
            }
        }
        assert_eq!(sin_cos([0.0f32]), [(0.0, 1.0)]);
        for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let [(s, c), (s1, c1)] = sin_cos([0.5f32, x]);
            assert_eq!((s, c), 0.5f32.sin_cos(), "a non-finite neighbour sends the batch to std");
            assert!(s1.is_nan() && c1.is_nan(), "{x}");
        }
        assert_eq!(coulomb(0.5, 2.0, -1.0), 2.0);
        assert_eq!(coulomb(-0.5, 2.0, -1.0), -1.0);
        assert_eq!(coulomb(0.0, 2.0, -1.0), 0.0);
        assert_eq!(fma(3.0, 4.0, 5.0), 17.0);
    }
}

/// The f32 kernel with its core-only half (`std = false, scalar = "f32"`).
mod f32_core {
    include!("kernel_f32.rs");
    include!("kernel_f32_core.rs");
    include!("kernel_tanh.rs");

    /// What an f32 core module's `tanh` is (`module::tanh_items`).
    fn tanh(x: f32) -> f32 {
        tanh_f64(f64::from(x)) as f32
    }

    #[test]
    fn tanh_is_within_an_ulp_of_the_rounded_f64_one() {
        // Against std's f64 tanh rounded to f32, not std's f32 tanh, which can be two ulps off
        // (x = -0.23620476 gives -0.23190777; the rounded value is -0.2319078).
        for x in super::samples().map(|x| x as f32).chain([0.0, 1e-30, 0.5, 9.0, 10.0, 1e30]) {
            for x in [x, -x] {
                let (t, t0) = (tanh(x), f64::from(x).tanh() as f32);
                assert!((t - t0).abs() <= t0.abs() * f32::EPSILON, "x = {x:e}: {t} vs {t0}");
            }
        }
        assert!(tanh(f32::NAN).is_nan());
    }

    #[test]
    fn sin_cos_is_within_an_ulp_of_one_of_std() {
        let worst = super::check_f32(super::samples_f32(1.3e7), |x| sin_cos([x])[0]);
        assert!(worst > 0.0, "the comparison ran");
        eprintln!("f32 core kernel: worst difference {worst:e} (f32::EPSILON {:e})", f32::EPSILON);
    }

    #[test]
    fn sin_cos_edges() {
        let pio2 = std::f64::consts::FRAC_PI_2;
        for k in [1.0, 3.0, 3000.0, 3900.0, 1e5, 7e5, 8e6] {
            let x = (k * pio2) as f32;
            for x in [x, f32::from_bits(x.to_bits() + 1), f32::from_bits(x.to_bits() - 1)] {
                super::check_f32([x].into_iter(), |x| sin_cos([x])[0]);
            }
        }
        // Small angles in a batch sent beyond the fast path by a large one: n = -1, 0, 1 there.
        for x in [-2.0f32, -1.0, -0.1, 0.0, 0.1, 1.0, 2.0] {
            let [(s, c), _] = sin_cos([x, 1.0e5]);
            assert!((s - x.sin()).abs() <= f32::EPSILON && (c - x.cos()).abs() <= f32::EPSILON, "{x}");
        }
        for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            let [(s, c), (s1, c1)] = sin_cos([0.5f32, x]);
            assert!((s - 0.5f32.sin()).abs() <= f32::EPSILON && (c - 0.5f32.cos()).abs() <= f32::EPSILON);
            assert!(s1.is_nan() && c1.is_nan(), "{x}");
        }
        assert_eq!(fma(3.0, 4.0, 5.0), 17.0);
    }
}
