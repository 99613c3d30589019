// The std half of the f32 kernel (see kernel_f32.rs).

// `#[inline]`, not `#[inline(always)]`: an optimised build inlines it anyway (one
// instruction), and a debug build, which LLVM would otherwise inline into every one of tens
// of thousands of calls with a debug-info scope each, compiles much faster without
// (the 32-joint humanoid's module: LLVM 7.4 -> 4.9 s in a dev build).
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
