// The numeric helpers of an f32 module (`scalar = "f32"`): this file, with `kernel_f32_std.rs`
// (the default) or `kernel_f32_core.rs` (no_std). As with the f64 kernel (kernel.rs), both pairs
// are compiled into dyngen, where their tests check them against `f32::sin_cos`, and emitted as
// they are. Everything here is single precision, for FPUs that have no f64: the fast path's
// reduction and polynomials are f32 arithmetic only. Keep them free of `use` items.
//
// The polynomials are Cephes' sinf and cosf (Cephes Math Library, Copyright 1984, 1987, 1989
// by Stephen L. Moshier; distributed under the terms its author gives for free use).

/// `(sin x, cos x)` of every entry, within an ulp of 1 of `f32::sin_cos`. Angles up to 6000 rad
/// in magnitude go through an inlined single-precision reduction and polynomials; if any entry
/// is larger (or not a number), all go through the half's `sin_cos_beyond`.
#[allow(dead_code)]
#[inline(never)]
fn sin_cos<const M: usize>(x: [f32; M]) -> [(f32, f32); M] {
    // As in the f64 kernel: every comparison (a reduction that vectorises), and `map`, which
    // writes the result in place.
    let mut fast = true;
    for v in &x {
        fast &= v.abs() <= SIN_COS_FAST;
    }
    if fast { x.map(sin_cos_reduced) } else { x.map(sin_cos_beyond) }
}

/// The fast path's limit: [`sin_cos_reduced`] is exact enough up to here.
#[allow(dead_code)]
const SIN_COS_FAST: f32 = 6.0e3;

/// `(sin x, cos x)` for |x| <= 6000: x = n pi/2 + r with |r| <= pi/4, by a three-part
/// Cody-Waite reduction. The first two parts of pi/2 have 12 significant bits, so n times them
/// is exact for n < 2^12; `x - n P1` is exact, and the other two products join it together.
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_reduced(x: f32) -> (f32, f32) {
    // 1.5 * 2^23: adding it rounds to an integer, which then sits in the low mantissa bits.
    const ROUND: f32 = 12582912.0;
    const P1: f32 = 1.5708008;
    const P2: f32 = -4.4535846e-6;
    const P3: f32 = -8.705516e-10;
    let k = x * ::core::f32::consts::FRAC_2_PI + ROUND;
    let quadrant = k.to_bits();
    let n = k - ROUND;
    let r = (x - n * P1) - (n * P2 + n * P3);
    sin_cos_quadrant(r, quadrant)
}

/// `(sin x, cos x)` from `x = n pi/2 + r`, |r| <= pi/4, and the low bits of n (`quadrant`):
/// Cephes' polynomials, then the quadrant's signs and swap, on the bits. (`quadrant` can be
/// all ones in its low bits, for n = -1 from an f64 reduction: the increment wraps.)
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_quadrant(r: f32, quadrant: u32) -> (f32, f32) {
    const S1: f32 = -0.16666655;
    const S2: f32 = 0.008332161;
    const S3: f32 = -0.00019515296;
    const C1: f32 = 0.041666646;
    const C2: f32 = -0.0013887316;
    const C3: f32 = 2.4433157e-5;
    let z = r * r;
    let s = fma(r * z, fma(z, fma(z, S3, S2), S1), r);
    let c = fma(z * z, fma(z, fma(z, C3, C2), C1), fma(-0.5, z, 1.0));
    let swap = 0u32.wrapping_sub(quadrant & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let sin = (sb & !swap) | (cb & swap);
    let cos = (cb & !swap) | (sb & swap);
    (f32::from_bits(sin ^ ((quadrant & 2) << 30)), f32::from_bits(cos ^ ((quadrant.wrapping_add(1) & 2) << 30)))
}

/// Coulomb friction's level: `plus` for x > 0, `minus` for x < 0, 0 at x = 0 (and for NaN).
#[allow(dead_code)]
#[inline(always)]
fn coulomb(x: f32, plus: f32, minus: f32) -> f32 {
    if x > 0.0 {
        plus
    } else if x < 0.0 {
        minus
    } else {
        0.0
    }
}
