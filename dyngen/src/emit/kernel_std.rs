// The std half of the kernel (see kernel.rs): `fma` through `f64::mul_add` where the target
// fuses, and std's `f64::sin_cos` for angles beyond the fast path.

// `#[inline]`, not `#[inline(always)]`: an optimised build inlines it anyway (one
// instruction), and a debug build, which LLVM would otherwise inline into every one of tens
// of thousands of calls with a debug-info scope each, compiles much faster without
// (the 32-joint humanoid's module: LLVM 7.4 -> 4.9 s in a dev build).
/// `a * b + c`, fused into one rounding where the target has FMA (`-C target-cpu=native` on
/// most x86-64 and every aarch64 machine), plain otherwise.
#[allow(dead_code)]
#[inline]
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

/// `(sin x, cos x)` of an angle beyond the fast path's 1e6 rad (or not a number): std's.
#[allow(dead_code)]
#[inline(always)]
fn sin_cos_beyond(x: f64) -> (f64, f64) {
    x.sin_cos()
}
