// The core-only half of the kernel (see kernel.rs), for `std = false`: no `f64::mul_add` and
// no `f64::sin_cos`, which need std.

// `#[inline]`, not `#[inline(always)]`: see kernel_std.rs.
/// `a * b + c`, unfused: core has no fused multiply-add. (LLVM does not contract it either:
/// Rust does not allow contraction.) Results can differ from the std module's fused ones in
/// the last bits, as any reordering of floating-point operations does.
#[allow(dead_code)]
#[inline]
fn fma(a: f64, b: f64, c: f64) -> f64 {
    a * b + c
}

/// `(sin x, cos x)` of an angle beyond the fast path's 1e6 rad, for |x| up to 1e10 within an
/// ulp of std's: x = n pi/2 + r by an eight-part Cody-Waite reduction.
/// Each part of pi/2 has 20 significant bits, so n times it is exact for n < 2^33; the parts
/// hold pi/2 to 160 bits, and the first subtractions cancel exactly. Beyond 2^33 pi/2
/// (1.35e10 rad) the products round, and the result loses accuracy as |x| grows. Not-a-number
/// and infinities give not-a-number.
#[allow(dead_code)]
#[inline(never)]
fn sin_cos_beyond(x: f64) -> (f64, f64) {
    const ROUND: f64 = 6755399441055744.0;
    const PARTS: [f64; 8] = [
        1.5707950592041016,
        1.2675900507019833e-6,
        7.443542310303641e-13,
        5.170176613476942e-19,
        6.368316315668184e-25,
        8.47842697846967e-32,
        6.81898737670971e-39,
        4.916229952449383e-45,
    ];
    let k = x * ::core::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = k.to_bits();
    let n = k - ROUND;
    let mut r = x;
    for p in PARTS {
        r -= n * p;
    }
    sin_cos_quadrant(r, quadrant)
}
