// The std half of the f32 kernel (see kernel_f32.rs).

// `#[inline]`, not `#[inline(always)]`: see kernel_std.rs.
/// `a * b + c`, fused into one rounding where the target has FMA, plain otherwise.
#[allow(dead_code)]
#[inline]
fn fma(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(any(target_feature = "fma", target_arch = "aarch64"))]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(any(target_feature = "fma", target_arch = "aarch64")))]
    {
        a * b + c
    }
}

/// `(sin x, cos x)` of an angle beyond the fast path's 6000 rad (or not a number): std's.
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_beyond(x: f32) -> (f32, f32) {
    x.sin_cos()
}
