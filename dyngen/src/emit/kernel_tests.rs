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
