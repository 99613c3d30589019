//! What the benches share.

/// A fixed set of pseudo-random states, so that branch predictors see varied inputs.
pub fn states<const N: usize>() -> Vec<[[f64; N]; 3]> {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    (0..64).map(|_| [(); 3].map(|_| std::array::from_fn(|_| next()))).collect()
}
