//! Angles as the robot file writes them: radians as numbers, or strings such as
//! `"90deg"`, `"-pi/2"`, `"pi"`, `"2*pi/3"`. Multiples of pi/2 are kept exact, so that
//! cos(pi/2) is 0 and not 6e-17.

use std::f64::consts::{FRAC_PI_2, PI};

/// An angle with its exact quarter-turn count when it has one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    /// The value in radians.
    pub radians: f64,
    /// `Some(k)` when the angle is exactly k*pi/2.
    pub quarter_turns: Option<i64>,
}

/// Numeric radians this close to k*pi/2 are taken as exactly k*pi/2
/// (a literal such as 1.5707963267948966 is pi/2 rounded to f64).
const SNAP: f64 = 1e-12;

impl Angle {
    /// Zero, exactly.
    pub const ZERO: Angle = Angle { radians: 0.0, quarter_turns: Some(0) };

    /// An angle given in radians as a number.
    pub fn from_radians(x: f64) -> Angle {
        let k = (x / FRAC_PI_2).round();
        if (x - k * FRAC_PI_2).abs() <= SNAP * x.abs().max(1.0) && k.abs() < 1e9 {
            Angle::quarters(k as i64)
        } else {
            Angle { radians: x, quarter_turns: None }
        }
    }

    /// Exactly k*pi/2.
    pub fn quarters(k: i64) -> Angle {
        Angle { radians: k as f64 * FRAC_PI_2, quarter_turns: Some(k) }
    }

    /// (cos, sin), exact for multiples of pi/2.
    pub fn cos_sin(self) -> (f64, f64) {
        match self.quarter_turns {
            Some(k) => match k.rem_euclid(4) {
                0 => (1.0, 0.0),
                1 => (0.0, 1.0),
                2 => (-1.0, 0.0),
                _ => (0.0, -1.0),
            },
            None => (self.radians.cos(), self.radians.sin()),
        }
    }

    /// Splits the angle into k*pi/2 plus a rest in [-pi/4, pi/4], the rest being 0 for exact
    /// quarter turns.
    pub fn split_quarters(self) -> (i64, f64) {
        match self.quarter_turns {
            Some(k) => (k, 0.0),
            None => {
                let k = (self.radians / FRAC_PI_2).round();
                (k as i64, self.radians - k * FRAC_PI_2)
            }
        }
    }

    /// Parses the string form. Accepted: `[-]N`, `[-]Ndeg`, `[-]Nrad`, `[-][N*]pi[/M]`.
    pub fn parse(text: &str) -> Result<Angle, String> {
        let t: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        let bad = || {
            format!(
                "cannot read angle {text:?}: write radians as a number, or a string such as \"90deg\", \"-pi/2\", \"2*pi/3\" or \"0.5rad\""
            )
        };
        let (neg, body) = match t.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, t.strip_prefix('+').unwrap_or(&t)),
        };
        if body.is_empty() {
            return Err(bad());
        }
        let number = |s: &str| -> Result<f64, String> {
            let v: f64 = s.parse().map_err(|_| bad())?;
            if v.is_finite() { Ok(v) } else { Err(bad()) }
        };
        let angle = if let Some(deg) = body.strip_suffix("deg") {
            let v = number(deg)?;
            let quarters = v / 90.0;
            if quarters.fract() == 0.0 && quarters.abs() < 1e9 {
                Angle::quarters(quarters as i64)
            } else {
                Angle { radians: v.to_radians(), quarter_turns: None }
            }
        } else if let Some(rad) = body.strip_suffix("rad") {
            Angle::from_radians(number(rad)?)
        } else if body.contains("pi") {
            let (num, den) = match body.split_once('/') {
                Some((n, d)) => (n, number(d)?),
                None => (body, 1.0),
            };
            if den == 0.0 {
                return Err(bad());
            }
            let mult = match num {
                "pi" => 1.0,
                _ => number(num.strip_suffix("*pi").ok_or_else(bad)?)?,
            };
            // mult*pi/den is k*pi/2 exactly when 2*mult/den is an integer.
            let halves = 2.0 * mult / den;
            if halves.fract() == 0.0 && halves.abs() < 1e9 && (2.0 * mult) % den == 0.0 {
                Angle::quarters(halves as i64)
            } else {
                Angle { radians: mult * PI / den, quarter_turns: None }
            }
        } else {
            Angle::from_radians(number(body)?)
        };
        Ok(if neg { angle.neg() } else { angle })
    }

    fn neg(self) -> Angle {
        Angle { radians: -self.radians, quarter_turns: self.quarter_turns.map(|k| -k) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turns_are_exact() {
        for (s, k) in [("90deg", 1), ("-90deg", -1), ("pi", 2), ("-pi/2", -1), ("3*pi/2", 3), ("180 deg", 2)] {
            let a = Angle::parse(s).unwrap();
            assert_eq!(a.quarter_turns, Some(k), "{s}");
        }
        assert_eq!(Angle::parse("-pi/2").unwrap().cos_sin(), (0.0, -1.0));
        assert_eq!(Angle::from_radians(FRAC_PI_2).cos_sin(), (0.0, 1.0));
        assert_eq!(Angle::from_radians(-PI).cos_sin(), (-1.0, 0.0));
    }

    #[test]
    fn other_angles_are_numeric() {
        let a = Angle::parse("30deg").unwrap();
        assert_eq!(a.quarter_turns, None);
        assert!((a.radians - PI / 6.0).abs() < 1e-15);
        assert!((Angle::parse("2*pi/3").unwrap().radians - 2.0 * PI / 3.0).abs() < 1e-15);
        assert!((Angle::parse("0.25rad").unwrap().radians - 0.25).abs() < 1e-15);
        // 1.5708 is not pi/2: a user who rounded gets what they wrote.
        assert_eq!(Angle::parse("1.5708").unwrap().quarter_turns, None);
        let (k, rest) = Angle::from_radians(1.7).split_quarters();
        assert_eq!(k, 1);
        assert!((rest - (1.7 - FRAC_PI_2)).abs() < 1e-15);
    }

    #[test]
    fn garbage_is_rejected() {
        for s in ["", "deg", "pie", "90 degrees", "pi/0", "x*pi", "nan", "inf"] {
            assert!(Angle::parse(s).is_err(), "{s}");
        }
    }
}
