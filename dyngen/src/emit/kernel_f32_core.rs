// The core-only half of the f32 kernel (see kernel_f32.rs), for `std = false`.

// `#[inline]`, not `#[inline(always)]`: see kernel_std.rs.
/// `a * b + c`, unfused: core has no fused multiply-add.
#[allow(dead_code)]
#[inline]
fn fma(a: f32, b: f32, c: f32) -> f32 {
    a * b + c
}

/// `(sin x, cos x)` of an angle beyond the fast path's 6000 rad: the reduction in f64 (software
/// arithmetic on a single-precision FPU, but only on this rare path), then the f32 polynomials.
/// The three parts of pi/2 have 30 significant bits, so n times them is exact for n < 2^23:
/// within an ulp of 1 of `f32::sin_cos` up to 1.3e7 rad; beyond that the products round and
/// accuracy falls as |x| grows. Not-a-number and infinities give not-a-number.
#[allow(dead_code)]
#[inline(never)]
fn sin_cos_beyond(x: f32) -> (f32, f32) {
    const ROUND: f64 = 6755399441055744.0;
    const P1: f64 = 1.5707963276654482;
    const P2: f64 = -8.705515692000731e-10;
    const P3: f64 = -3.50343439808993e-19;
    let x = x as f64;
    let k = x * ::core::f64::consts::FRAC_2_PI + ROUND;
    let quadrant = k.to_bits() as u32;
    let n = k - ROUND;
    let r = ((x - n * P1) - n * P2) - n * P3;
    sin_cos_quadrant(r as f32, quadrant)
}
