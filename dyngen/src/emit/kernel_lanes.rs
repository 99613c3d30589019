// Two lanes of f64, for the statements of mirrored limbs that the emitter pairs (`mirror.rs`):
// one SSE2 register on x86-64, one NEON register on aarch64, a pair of numbers elsewhere.
// Each operation is the scalar one on each lane, `fma` included (fused exactly where the
// module's scalar `fma` is: `LANES_FUSED`), so a paired body computes the scalar body's bits.
// `#[inline]`, not `#[inline(always)]`: see kernel_std.rs.

/// A left limb's value and its mirror's.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[derive(Clone, Copy)]
#[allow(dead_code)]
struct F64x2(::core::arch::x86_64::__m128d);

/// A left limb's value and its mirror's.
#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
#[derive(Clone, Copy)]
#[allow(dead_code)]
struct F64x2(::core::arch::aarch64::float64x2_t);

/// A left limb's value and its mirror's.
#[cfg(not(any(all(target_arch = "x86_64", target_feature = "sse2"), all(target_arch = "aarch64", target_feature = "neon"))))]
#[derive(Clone, Copy)]
#[allow(dead_code)]
struct F64x2([f64; 2]);

// SAFETY, for every `unsafe` block below: the intrinsics are those of the target feature the
// type's `cfg` requires (SSE2, NEON, FMA), enabled for the whole build, and none touches memory.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[allow(dead_code, unsafe_code)]
impl F64x2 {
    #[inline]
    fn new(a: f64, b: f64) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_set_pd(b, a)) }
    }
    #[inline]
    fn splat(x: f64) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_set1_pd(x)) }
    }
    #[inline]
    fn lane0(self) -> f64 {
        unsafe { ::core::arch::x86_64::_mm_cvtsd_f64(self.0) }
    }
    #[inline]
    fn lane1(self) -> f64 {
        unsafe { ::core::arch::x86_64::_mm_cvtsd_f64(::core::arch::x86_64::_mm_unpackhi_pd(self.0, self.0)) }
    }
    #[inline]
    fn add_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_add_pd(self.0, o.0)) }
    }
    #[inline]
    fn sub_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_sub_pd(self.0, o.0)) }
    }
    #[inline]
    fn mul_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_mul_pd(self.0, o.0)) }
    }
    #[inline]
    fn div_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_div_pd(self.0, o.0)) }
    }
    /// The lanes with their sign bits xored with `signs`' (-0.0 flips, 0.0 keeps).
    #[inline]
    fn xor(self, signs: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::x86_64::_mm_xor_pd(self.0, signs.0)) }
    }
    #[inline]
    fn fused(self, b: F64x2, c: F64x2) -> F64x2 {
        #[cfg(target_feature = "fma")]
        {
            unsafe { F64x2(::core::arch::x86_64::_mm_fmadd_pd(self.0, b.0, c.0)) }
        }
        #[cfg(not(target_feature = "fma"))]
        {
            self.mul_lanes(b).add_lanes(c)
        }
    }
}

#[cfg(all(target_arch = "aarch64", target_feature = "neon"))]
#[allow(dead_code, unsafe_code)]
impl F64x2 {
    #[inline]
    fn new(a: f64, b: f64) -> F64x2 {
        unsafe {
            let low = ::core::arch::aarch64::vdupq_n_f64(a);
            F64x2(::core::arch::aarch64::vsetq_lane_f64::<1>(b, low))
        }
    }
    #[inline]
    fn splat(x: f64) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vdupq_n_f64(x)) }
    }
    #[inline]
    fn lane0(self) -> f64 {
        unsafe { ::core::arch::aarch64::vgetq_lane_f64::<0>(self.0) }
    }
    #[inline]
    fn lane1(self) -> f64 {
        unsafe { ::core::arch::aarch64::vgetq_lane_f64::<1>(self.0) }
    }
    #[inline]
    fn add_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vaddq_f64(self.0, o.0)) }
    }
    #[inline]
    fn sub_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vsubq_f64(self.0, o.0)) }
    }
    #[inline]
    fn mul_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vmulq_f64(self.0, o.0)) }
    }
    #[inline]
    fn div_lanes(self, o: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vdivq_f64(self.0, o.0)) }
    }
    /// The lanes with their sign bits xored with `signs`' (-0.0 flips, 0.0 keeps).
    #[inline]
    fn xor(self, signs: F64x2) -> F64x2 {
        unsafe {
            use ::core::arch::aarch64::{veorq_u64, vreinterpretq_f64_u64, vreinterpretq_u64_f64};
            F64x2(vreinterpretq_f64_u64(veorq_u64(vreinterpretq_u64_f64(self.0), vreinterpretq_u64_f64(signs.0))))
        }
    }
    #[inline]
    fn fused(self, b: F64x2, c: F64x2) -> F64x2 {
        unsafe { F64x2(::core::arch::aarch64::vfmaq_f64(c.0, self.0, b.0)) }
    }
}

#[cfg(not(any(all(target_arch = "x86_64", target_feature = "sse2"), all(target_arch = "aarch64", target_feature = "neon"))))]
#[allow(dead_code)]
impl F64x2 {
    #[inline]
    fn new(a: f64, b: f64) -> F64x2 {
        F64x2([a, b])
    }
    #[inline]
    fn splat(x: f64) -> F64x2 {
        F64x2([x, x])
    }
    #[inline]
    fn lane0(self) -> f64 {
        self.0[0]
    }
    #[inline]
    fn lane1(self) -> f64 {
        self.0[1]
    }
    #[inline]
    fn add_lanes(self, o: F64x2) -> F64x2 {
        F64x2([self.0[0] + o.0[0], self.0[1] + o.0[1]])
    }
    #[inline]
    fn sub_lanes(self, o: F64x2) -> F64x2 {
        F64x2([self.0[0] - o.0[0], self.0[1] - o.0[1]])
    }
    #[inline]
    fn mul_lanes(self, o: F64x2) -> F64x2 {
        F64x2([self.0[0] * o.0[0], self.0[1] * o.0[1]])
    }
    #[inline]
    fn div_lanes(self, o: F64x2) -> F64x2 {
        F64x2([self.0[0] / o.0[0], self.0[1] / o.0[1]])
    }
    /// The lanes with their sign bits xored with `signs`' (-0.0 flips, 0.0 keeps).
    #[inline]
    fn xor(self, signs: F64x2) -> F64x2 {
        let x = |a: f64, s: f64| f64::from_bits(a.to_bits() ^ s.to_bits());
        F64x2([x(self.0[0], signs.0[0]), x(self.0[1], signs.0[1])])
    }
    #[inline]
    fn fused(self, b: F64x2, c: F64x2) -> F64x2 {
        F64x2([fma(self.0[0], b.0[0], c.0[0]), fma(self.0[1], b.0[1], c.0[1])])
    }
}

#[allow(dead_code)]
impl F64x2 {
    /// `self * b + c` on each lane, as the module's scalar `fma` computes it.
    #[inline]
    fn fma(self, b: F64x2, c: F64x2) -> F64x2 {
        if LANES_FUSED { self.fused(b, c) } else { self.mul_lanes(b).add_lanes(c) }
    }
    /// The lanes whose flag is set negated.
    #[inline]
    fn flip(self, first: bool, second: bool) -> F64x2 {
        self.xor(F64x2::new(if first { -0.0 } else { 0.0 }, if second { -0.0 } else { 0.0 }))
    }
}

impl ::core::ops::Add for F64x2 {
    type Output = F64x2;
    #[inline]
    fn add(self, o: F64x2) -> F64x2 {
        F64x2::add_lanes(self, o)
    }
}

impl ::core::ops::Sub for F64x2 {
    type Output = F64x2;
    #[inline]
    fn sub(self, o: F64x2) -> F64x2 {
        F64x2::sub_lanes(self, o)
    }
}

impl ::core::ops::Mul for F64x2 {
    type Output = F64x2;
    #[inline]
    fn mul(self, o: F64x2) -> F64x2 {
        F64x2::mul_lanes(self, o)
    }
}

impl ::core::ops::Div for F64x2 {
    type Output = F64x2;
    #[inline]
    fn div(self, o: F64x2) -> F64x2 {
        F64x2::div_lanes(self, o)
    }
}

impl ::core::ops::Neg for F64x2 {
    type Output = F64x2;
    #[inline]
    fn neg(self) -> F64x2 {
        self.xor(F64x2::splat(-0.0))
    }
}
