//! Numbers a rounding apart as one number.
//!
//! The derivation reaches some numbers along several paths whose roundings differ in the last
//! bits (the floating Talos's module held 0.043899975 as eight constants a few ulps apart, and
//! the whole robot's `1/m` as one or two), and whether two paths round alike depends on the
//! robot's values. Kept apart, such numbers make two graph nodes or two constants at one value
//! of a mass and one at another, so an edit of a mass changed the statements of whole
//! functions, or renumbered the constants they read, instead of the constants' values alone.
//! The expression graph ([`super::Graph::canonical`]) and the emitted constants table both
//! take their numbers through [`Nearest`].

use std::collections::{BTreeSet, HashMap};

/// How close, relatively, two numbers are to be one: far above the last-bit differences of a
/// number reached by different roundings (a few ulps, 1e-15), far below any difference between
/// two of a robot's own numbers, and below what any output's accuracy is checked to (1e-10
/// against Pinocchio).
pub const SAME: f64 = 1e-12;

/// The numbers met so far, each to the one that stands for it.
#[derive(Clone, Debug, Default)]
pub struct Nearest {
    /// Every number met (its bits), to the one that stands for it.
    met: HashMap<u64, f64>,
    /// The numbers that stand for others, by sign and magnitude.
    representatives: BTreeSet<(bool, u64)>,
}

impl Nearest {
    /// The number that stands for `v`: the first met within [`SAME`] of it, relatively (the
    /// nearer where there are two, the smaller in magnitude when both are as near), else `v`
    /// itself, which then stands for the numbers met after it. 0 and non-finite numbers stand
    /// for themselves.
    pub fn of(&mut self, v: f64) -> f64 {
        if v == 0.0 || !v.is_finite() {
            return v;
        }
        if let Some(&r) = self.met.get(&v.to_bits()) {
            return r;
        }
        let (negative, size) = (v < 0.0, v.abs());
        let key = (negative, size.to_bits());
        let near = |k: Option<&(bool, u64)>| {
            k.filter(|k| k.0 == negative).map(|k| f64::from_bits(k.1)).filter(|r| (r - size).abs() <= SAME * size)
        };
        let below = near(self.representatives.range(..key).next_back());
        let above = near(self.representatives.range(key..).next());
        let r = match (below, above) {
            (Some(b), Some(a)) => Some(if size - b <= a - size { b } else { a }),
            (b, a) => b.or(a),
        };
        let r = match r {
            Some(r) if negative => -r,
            Some(r) => r,
            None => {
                self.representatives.insert(key);
                v
            }
        };
        self.met.insert(v.to_bits(), r);
        r
    }
}
