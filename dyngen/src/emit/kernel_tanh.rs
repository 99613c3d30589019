// The core-only hyperbolic tangent (see kernel.rs), emitted with `kernel_core.rs` and
// `kernel_f32_core.rs` for `std = false`: core has no `f64::tanh`. Coulomb friction's smooth
// form is its one user.

/// `tanh x` without std, within a few ulps of std's: `e / (e + 2)` with `e = expm1(2|x|)`,
/// the sign put back. expm1 reduces `y = k ln 2 + r` with |r| <= ln 2 / 2 (a two-part
/// Cody-Waite split: k times the 32-bit head of ln 2 is exact) and sums expm1(r) by its Taylor
/// series to r^14 / 14!, whose remainder is below 1e-19 of r; then
/// `expm1 y = 2^k expm1 r + (2^k - 1)`. Beyond |x| = 22, tanh x rounds to +-1. Not-a-number
/// gives not-a-number.
#[allow(dead_code)]
#[inline(never)]
fn tanh_f64(x: f64) -> f64 {
    const LN2_HI: f64 = 0.6931471803691238;
    const LN2_LO: f64 = 1.9082149292705877e-10;
    const SIGN: u64 = 1 << 63;
    let a = f64::from_bits(x.to_bits() & !SIGN);
    if a.is_nan() {
        return x;
    }
    let t = if a >= 22.0 {
        1.0
    } else {
        let y = 2.0 * a;
        // 1.5 * 2^52: adding it rounds to an integer.
        const ROUND: f64 = 6755399441055744.0;
        let n = (y * ::core::f64::consts::LOG2_E + ROUND) - ROUND;
        let r = (y - n * LN2_HI) - n * LN2_LO;
        // Horner's rule over 1/k!, k = 14 down to 2 (plain multiply-adds: the f32 kernel's `fma`
        // is single precision).
        const INV_FACTORIALS: [f64; 12] = [
            1.6059043836821613e-10,
            2.08767569878681e-09,
            2.505210838544172e-08,
            2.755731922398589e-07,
            2.7557319223985893e-06,
            2.48015873015873e-05,
            0.0001984126984126984,
            0.001388888888888889,
            0.008333333333333333,
            0.041666666666666664,
            0.16666666666666666,
            0.5,
        ];
        let mut p = 1.1470745597729725e-11;
        for c in INV_FACTORIALS {
            p = p * r + c;
        }
        let em1_r = r + r * r * p;
        // n is an integer in 0..=64 here, so 2^n is exact.
        let scale = f64::from_bits(((n as i64 + 1023) as u64) << 52);
        let e = scale * em1_r + (scale - 1.0);
        e / (e + 2.0)
    };
    f64::from_bits(t.to_bits() | (x.to_bits() & SIGN))
}
