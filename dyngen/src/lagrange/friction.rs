//! Friction at a joint: viscous, and Coulomb's in its sign form or its smooth one.

use crate::sym::{Graph, Id};

/// What multiplies the Coulomb levels c+ and c- at velocity `qd`: the Iverson brackets
/// [qd > 0] and [qd < 0] of the sign form, or with a smoothing scale s the weights
/// t (1 + t) / 2 and t (t - 1) / 2 of `t = tanh(qd / s)`, which tend to the brackets as |qd|
/// grows past s. Either way `c+ w+ + c- w-` opposes the motion (c+ >= 0 >= c-).
pub(super) fn coulomb_weights(g: &mut Graph, qd: Id, smooth: Option<f64>) -> [Id; 2] {
    match smooth {
        None => [g.coulomb(qd, 1.0, 0.0), g.coulomb(qd, 0.0, 1.0)],
        Some(scale) => {
            let t = tanh_of(g, qd, scale);
            let sq = g.product([t, t]);
            [g.linear([(t, 0.5), (sq, 0.5)], 0.0), g.linear([(t, -0.5), (sq, 0.5)], 0.0)]
        }
    }
}

/// `tanh(qd / scale)`.
fn tanh_of(g: &mut Graph, qd: Id, scale: f64) -> Id {
    let x = g.scale(qd, 1.0 / scale);
    g.tanh(x)
}

/// Coulomb friction `c+ w+ + c- w-` ([`coulomb_weights`]). Numeric levels make one node in
/// the sign form (`coulomb(qd, c+, c-)`), and `a t + b t^2` with a = (c+ - c-)/2 and
/// b = (c+ + c-)/2 in the smooth one: `c tanh(qd / s)` for symmetric levels.
pub(super) fn coulomb_friction(g: &mut Graph, qd: Id, [plus, minus]: [Id; 2], smooth: Option<f64>) -> Id {
    match (g.as_const(plus), g.as_const(minus), smooth) {
        (Some(p), Some(n), None) => g.coulomb(qd, p, n),
        (Some(p), Some(n), Some(_)) if p == 0.0 && n == 0.0 => g.zero(),
        (Some(p), Some(n), Some(scale)) => {
            let t = tanh_of(g, qd, scale);
            let sq = g.product([t, t]);
            g.linear([(t, (p - n) / 2.0), (sq, (p + n) / 2.0)], 0.0)
        }
        _ => {
            let [pos, neg] = coulomb_weights(g, qd, smooth);
            let (a, b) = (g.mul(pos, plus), g.mul(neg, minus));
            g.add(a, b)
        }
    }
}
