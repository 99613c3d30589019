// The numeric helpers every generated module carries: this file, with `kernel_std.rs` (the
// default) or `kernel_core.rs` (no_std). Both pairs are compiled into dyngen (where their tests
// check them against std) and emitted as they are (`super::kernel_items`), so what is tested
// is what users run. Keep them free of `use` items; this file and kernel_core.rs use core only.
//
// The sine and cosine polynomials are fdlibm's __kernel_sin and __kernel_cos:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely granted,
//   provided that this notice is preserved.

/// `(sin x, cos x)` of every entry, within an ulp of std's. Angles up to 1e6 rad in magnitude
/// go through an inlined reduction and the fdlibm polynomials, which the compiler vectorises
/// across joints; if any entry is larger (or not a number), all go through the half's
/// `sin_cos_beyond`: std's `f64::sin_cos`, or the core-only reduction.
/// Kept out of line: inlined into a long function body, it measured slower (register pressure).
#[allow(dead_code)]
#[inline(never)]
fn sin_cos<const M: usize>(x: [f64; M]) -> [(f64, f64); M] {
    // Every comparison, not up to the first that fails: a reduction that vectorises, where
    // `all` branched once per angle. And `map`, which writes the result in place, where a
    // zeroed array filled in a loop was copied out (32 angles, AVX2: 135 -> 110 ns a call).
    let mut fast = true;
    for v in &x {
        fast &= v.abs() <= SIN_COS_FAST;
    }
    if fast { x.map(sin_cos_reduced) } else { x.map(sin_cos_beyond) }
}

/// The fast path's limit: [`sin_cos_reduced`] is exact enough up to here.
#[allow(dead_code)]
const SIN_COS_FAST: f64 = 1.0e6;

/// `(sin x, cos x)` for |x| <= 1e6: x = n pi/2 + r with |r| <= pi/4, by a two-part Cody-Waite
/// reduction (n times the 33-bit head of pi/2 is exact), then [`sin_cos_quadrant`].
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    // 1.5 * 2^52: adding it rounds to an integer, which then sits in the low mantissa bits.
    const ROUND: f64 = 6755399441055744.0;
    const PIO2_HI: f64 = 1.5707963267341256;
    const PIO2_LO: f64 = 6.077100506506192e-11;
    let k = fma(x, ::core::f64::consts::FRAC_2_PI, ROUND);
    let quadrant = k.to_bits();
    let n = k - ROUND;
    let r = fma(-n, PIO2_LO, fma(-n, PIO2_HI, x));
    sin_cos_quadrant(r, quadrant)
}

/// `(sin x, cos x)` from `x = n pi/2 + r`, |r| <= pi/4, and the low bits of n (`quadrant`):
/// fdlibm's polynomials, then the quadrant's signs and swap.
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_quadrant(r: f64, quadrant: u64) -> (f64, f64) {
    const S1: f64 = -0.16666666666666632;
    const S2: f64 = 0.00833333333332249;
    const S3: f64 = -0.0001984126982985795;
    const S4: f64 = 2.7557313707070068e-6;
    const S5: f64 = -2.5050760253406863e-8;
    const S6: f64 = 1.58969099521155e-10;
    const C1: f64 = 0.0416666666666666;
    const C2: f64 = -0.001388888888887411;
    const C3: f64 = 2.480158728947673e-5;
    const C4: f64 = -2.7557314351390663e-7;
    const C5: f64 = 2.087572321298175e-9;
    const C6: f64 = -1.1359647557788195e-11;
    // Estrin's scheme: three levels of multiply-adds where Horner's rule needs six.
    let z = r * r;
    let (z2, z4) = (z * z, (z * z) * (z * z));
    let ps = fma(z4, fma(z, S6, S5), fma(z2, fma(z, S4, S3), fma(z, S2, S1)));
    let s = fma(r * z, ps, r);
    let pc = fma(z4, fma(z, C6, C5), fma(z2, fma(z, C4, C3), fma(z, C2, C1)));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + z2 * pc);
    // Quadrant n mod 4 maps (s, c) to (s, c), (c, -s), (-s, -c), (-c, s). Done on the bits,
    // without branches: the quadrant of a joint angle is as good as random to a predictor.
    let swap = 0u64.wrapping_sub(quadrant & 1);
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let sin = (sb & !swap) | (cb & swap);
    let cos = (cb & !swap) | (sb & swap);
    (f64::from_bits(sin ^ ((quadrant & 2) << 62)), f64::from_bits(cos ^ (((quadrant + 1) & 2) << 62)))
}

/// Coulomb friction's level: `plus` for x > 0, `minus` for x < 0, 0 at x = 0 (and for NaN).
#[allow(dead_code)]
#[inline(always)]
fn coulomb(x: f64, plus: f64, minus: f64) -> f64 {
    if x > 0.0 {
        plus
    } else if x < 0.0 {
        minus
    } else {
        0.0
    }
}
