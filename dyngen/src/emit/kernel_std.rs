// The std half of the kernel (see kernel.rs): `fma` through `f64::mul_add` where the target
// fuses, and std's `f64::sin_cos` for batches with an angle beyond 1e6 rad.

/// `a * b + c`, fused into one rounding where the target has FMA (`-C target-cpu=native` on
/// most x86-64 and every aarch64 machine), plain otherwise.
#[allow(dead_code)]
#[inline(always)]
fn fma(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(any(target_feature = "fma", target_arch = "aarch64"))]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(any(target_feature = "fma", target_arch = "aarch64")))]
    {
        a * b + c
    }
}

/// `(sin x, cos x)` of every entry, within an ulp of std's. Angles up to 1e6 rad in magnitude
/// go through an inlined reduction and the fdlibm polynomials, which the compiler vectorises
/// across joints; if any entry is larger (or not a number), all go through `f64::sin_cos`.
/// Kept out of line: inlined into a long function body, it measured slower (register pressure).
#[allow(dead_code)]
#[inline(never)]
fn sin_cos<const M: usize>(x: [f64; M]) -> [(f64, f64); M] {
    let mut out = [(0.0, 0.0); M];
    if x.iter().all(|v| v.abs() <= 1.0e6) {
        for (o, v) in out.iter_mut().zip(x) {
            *o = sin_cos_reduced(v);
        }
    } else {
        for (o, v) in out.iter_mut().zip(x) {
            *o = v.sin_cos();
        }
    }
    out
}

