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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::{Env, Evaluator, Var};

    fn at(g: &Graph, roots: &[Id], qd: f64, params: &[f64]) -> Vec<f64> {
        Evaluator::new(g, roots).eval(g, &Env { qd: &[qd], params, ..Env::default() })
    }

    /// The sign form is the Iverson brackets; the smooth form's weights tend to them past the
    /// scale, vanish at rest, and give `c tanh(qd / s)` for symmetric levels; levels that are
    /// parameters weigh the same way.
    #[test]
    fn coulomb_friction_opposes_the_motion_in_both_forms() {
        let mut g = Graph::new(vec![0.0]);
        let qd = g.var(Var::Qd(0));
        let sign = coulomb_weights(&mut g, qd, None);
        for (v, want) in [(0.3, [1.0, 0.0]), (-0.3, [0.0, 1.0]), (0.0, [0.0, 0.0])] {
            assert_eq!(at(&g, &sign, v, &[]), want, "at qd = {v}");
        }
        let smooth = coulomb_weights(&mut g, qd, Some(0.01));
        assert_eq!(at(&g, &smooth, 0.0, &[]), [0.0, 0.0]);
        for (v, want) in [(0.5, [1.0, 0.0]), (-0.5, [0.0, 1.0])] {
            let w = at(&g, &smooth, v, &[]);
            assert!((w[0] - want[0]).abs() < 1e-12 && (w[1] - want[1]).abs() < 1e-12, "{w:?} at qd = {v}");
        }
        let (plus, minus) = (g.constant(0.2), g.constant(-0.1));
        let sign_form = coulomb_friction(&mut g, qd, [plus, minus], None);
        assert_eq!([0.4, -0.4, 0.0].map(|v| at(&g, &[sign_form], v, &[])[0]), [0.2, -0.1, 0.0]);
        let neg = g.constant(-0.2);
        let symmetric = coulomb_friction(&mut g, qd, [plus, neg], Some(0.05));
        for v in [0.01, -0.03, 0.2] {
            let want = 0.2 * (v / 0.05f64).tanh();
            assert!((at(&g, &[symmetric], v, &[])[0] - want).abs() < 1e-15, "at qd = {v}");
        }
        let (p, n) = (g.var(Var::Param(0)), g.var(Var::Param(1)));
        let symbolic = coulomb_friction(&mut g, qd, [p, n], None);
        assert_eq!([0.4, -0.4].map(|v| at(&g, &[symbolic], v, &[0.3, -0.25])[0]), [0.3, -0.25]);
    }
}
