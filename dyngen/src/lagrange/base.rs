//! Base parameters: the combinations of the standard parameters that the joint torques
//! determine, found numerically as SymPyBotics and Gautier's method do.
//!
//! The regressor is evaluated on random states and stacked, `W`. Its columns are taken in a
//! fixed order of preference, and a column is kept when it is independent of those kept
//! before it (Gram-Schmidt with reorthogonalisation, on columns scaled to unit length). A
//! column that is zero on every state is a parameter with no effect: it is dropped. A column
//! in the span of the kept ones, `W_d = W_B beta`, is grouped: each kept parameter's base
//! parameter is `pi_b + sum_d beta_bd pi_d`, and `Y_B (pi_B + beta pi_D) = Y pi`.
//!
//! The order follows Khalil and Bennis's grouping rules, which eliminate a revolute body's
//! `Iyy`, `mz` and `m` into its other parameters and the previous body's: bodies from the base
//! out, each as `Ixx, Ixy, Ixz, Iyz, Izz, mx, my, Iyy, mz, m`, then the joints' parameters. The
//! coefficients `beta` are lengths of the chain and products of them; each is snapped to the
//! exact value of the first such product within rounding of it (1, a2, a2^2, 2*a2*d3), and
//! named by it.

use super::regressor::{Layout, PER_BODY, PER_JOINT};
use crate::sym::{Env, Evaluator, Graph, Id};

/// Random states stacked beyond the fewest that give as many rows as columns.
const EXTRA_STATES: usize = 10;
/// A column whose part outside the kept columns' span is below this fraction of its length is
/// dependent on them.
const DEPENDENT: f64 = 1e-8;
/// A column below this fraction of the largest column's length is zero.
const ZERO: f64 = 1e-11;
/// A coefficient below this is zero.
const NEGLIGIBLE: f64 = 1e-12;

/// One base parameter: the standard parameters it combines, with their coefficients (the kept
/// parameter first, with coefficient 1), and its name.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameter {
    /// `(standard index, coefficient)`.
    pub terms: Vec<(usize, f64)>,
    /// How each term's coefficient is written, in the form of [`BaseParameter::name`]: `""`
    /// for 1, `"-"` for -1, `"a2^2*"`, `"-2*a2*d3*"`, or a number such as `"0.123457*"`.
    pub coefficients: Vec<String>,
    /// The combination written out, `Izz1 + Iyy2 + a2^2*m2`.
    pub name: String,
}

/// The base parameters of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// The standard parameter each base parameter is kept for: the base regressor's columns.
    pub kept: Vec<usize>,
    /// The base parameters, in the order of `kept`.
    pub params: Vec<BaseParameter>,
    /// Standard parameters with no effect on the torques.
    pub unidentifiable: Vec<usize>,
}

/// The order in which columns are offered: see the module documentation (a floating base's
/// body is the first body).
fn preference(layout: Layout) -> Vec<usize> {
    const BODY: [usize; PER_BODY] = [4, 5, 7, 8, 9, 1, 2, 6, 3, 0];
    let bodies = (0..layout.bodies()).flat_map(|j| BODY.iter().map(move |k| PER_BODY * j + k));
    let joints = (0..layout.joints * PER_JOINT).map(|k| layout.joint(0) + k);
    bodies.chain(joints).collect()
}

/// A deterministic generator of states (splitmix64), so that the same robot gives the same
/// base parameters on every build.
pub(super) struct States(pub(super) u64);

impl States {
    pub(super) fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // Uniform in [-1, 1).
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    // Eight running sums, which the compiler keeps in vector registers: one sum in order
    // waits for each addition (W's columns are about a thousand entries long).
    let mut sums = [0.0; 8];
    let (a8, b8) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f64 = a8.remainder().iter().zip(b8.remainder()).map(|(x, y)| x * y).sum();
    for (x, y) in a8.zip(b8) {
        for k in 0..8 {
            sums[k] += x[k] * y[k];
        }
    }
    sums.iter().sum::<f64>() + tail
}

/// One candidate value of a coefficient: a signed integer, length, product of two lengths or
/// sum of squares of two or three, kept compactly and written out only when it matches.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    value: f64,
    /// Lower is simpler; among matches the simplest wins.
    rank: u8,
    form: Form,
    /// Whether the value is minus the form's.
    negated: bool,
}

#[derive(Clone, Copy, Debug)]
enum Form {
    /// `k` (an integer, 1..=4).
    Integer(u8),
    /// `k * L_i` (k = 1 or 2).
    Length(u8, u16),
    /// `k * L_i * L_j` (k = 1 or 2), `i <= j`.
    Product(u8, u16, u16),
    /// `L_i^2 + s_j L_j^2 (+ s_k L_k^2)`, the indices distinct (`u16::MAX` for no third).
    Squares(u16, (u16, bool), (u16, bool)),
}

/// The coefficients a chain's lengths give, sorted by value, and how to write each.
struct Snapper<'a> {
    lengths: &'a [(String, f64)],
    table: Vec<Candidate>,
}

/// Sums of squares are tried over at most this many lengths (the last ones of the chain are
/// dropped beyond it: a long chain's coefficients are then written as numbers).
const MAX_SQUARED_LENGTHS: usize = 24;

impl<'a> Snapper<'a> {
    fn new(lengths: &'a [(String, f64)]) -> Snapper<'a> {
        let mut table = Vec::new();
        let mut push = |value: f64, rank: u8, form: Form| {
            table.push(Candidate { value, rank, form, negated: false });
            table.push(Candidate { value: -value, rank, form, negated: true });
        };
        for k in 1..=4u8 {
            push(k as f64, 0, Form::Integer(k));
        }
        let n = lengths.len();
        for (i, (_, v)) in lengths.iter().enumerate() {
            push(*v, 1, Form::Length(1, i as u16));
            push(2.0 * v, 2, Form::Length(2, i as u16));
        }
        for i in 0..n {
            for j in i..n {
                let v = lengths[i].1 * lengths[j].1;
                push(v, 3, Form::Product(1, i as u16, j as u16));
                push(2.0 * v, 4, Form::Product(2, i as u16, j as u16));
            }
        }
        let m = n.min(MAX_SQUARED_LENGTHS);
        let sq = |i: usize| lengths[i].1 * lengths[i].1;
        let none = (u16::MAX, true);
        for i in 0..m {
            for j in (0..m).filter(|&j| j != i) {
                for sj in [true, false] {
                    // The all-positive sum once, in index order.
                    if sj && j < i {
                        continue;
                    }
                    let v = sq(i) + if sj { sq(j) } else { -sq(j) };
                    push(v, 5, Form::Squares(i as u16, (j as u16, sj), none));
                    for k in (j + 1..m).filter(|&k| k != i) {
                        for sk in [true, false] {
                            if sj && sk && (j < i || k < i) {
                                continue;
                            }
                            let w = v + if sk { sq(k) } else { -sq(k) };
                            push(w, 6, Form::Squares(i as u16, (j as u16, sj), (k as u16, sk)));
                        }
                    }
                }
            }
        }
        table.sort_by(|a, b| a.value.total_cmp(&b.value).then(a.rank.cmp(&b.rank)));
        Snapper { lengths, table }
    }

    /// A coefficient's exact value and how it is written (`"a2^2*"`, `"-"` for -1, `""` for
    /// 1), or the coefficient itself in six digits when no candidate is within rounding of it.
    fn snap(&self, beta: f64) -> (f64, String) {
        let tol = 1e-11 * beta.abs().max(1.0);
        let lo = self.table.partition_point(|c| c.value < beta - tol);
        let best = self.table[lo..].iter().take_while(|c| c.value <= beta + tol).min_by_key(|c| c.rank);
        match best {
            Some(c) => (c.value, self.text(c)),
            None => (beta, format!("{}*", short(beta))),
        }
    }

    fn text(&self, c: &Candidate) -> String {
        let name = |i: u16| self.lengths[i as usize].0.as_str();
        // The form's own value may be negative (a length of -0.12 m): the sign written is
        // whether the coefficient is minus the form.
        let sign = if c.negated { "-" } else { "" };
        match c.form {
            Form::Integer(1) => sign.to_string(),
            Form::Integer(k) => format!("{sign}{k}*"),
            Form::Length(1, i) => format!("{sign}{}*", name(i)),
            Form::Length(k, i) => format!("{sign}{k}*{}*", name(i)),
            Form::Product(k, i, j) => {
                let p = if i == j { format!("{}^2", name(i)) } else { format!("{}*{}", name(i), name(j)) };
                if k == 1 { format!("{sign}{p}*") } else { format!("{sign}{k}*{p}*") }
            }
            Form::Squares(i, (j, sj), (k, sk)) => {
                let mut t = format!("{sign}({}^2 {} {}^2", name(i), if sj { "+" } else { "-" }, name(j));
                if k != u16::MAX {
                    t.push_str(&format!(" {} {}^2", if sk { "+" } else { "-" }, name(k)));
                }
                t.push_str(")*");
                t
            }
        }
    }
}

/// A number in six significant digits.
fn short(v: f64) -> String {
    let s = format!("{v:.5e}");
    match s.parse::<f64>() {
        Ok(x) if (1e-3..1e4).contains(&x.abs()) => {
            let digits = (5 - x.abs().log10().floor() as i32).max(0) as usize;
            let t = format!("{x:.digits$}");
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        }
        _ => s,
    }
}

/// The base parameters of the regressor `y` (`[coordinate][parameter]`, its columns as
/// `layout` places them), with the standard parameters' `names` and the chain's named
/// `lengths` for the coefficients. On a floating base, gravity in the base frame is drawn at
/// random too, as the base's orientation would turn it.
pub fn base_parameters(
    graph: &Graph,
    y: &[Vec<Id>],
    layout: Layout,
    names: &[String],
    lengths: &[(String, f64)],
) -> BaseParameters {
    let dof = y.len();
    let np = names.len();
    debug_assert_eq!(np, layout.count());
    let roots: Vec<Id> = y.iter().flatten().copied().collect();
    let eval = Evaluator::new(graph, &roots);
    // Twice as many rows as columns, and some.
    let states = 2 * np / dof.max(1) + EXTRA_STATES;
    let mut rng = States(0x0064_796E_6765_6E00 ^ np as u64);
    // Columns of W, `rows = dof * states`.
    let mut cols = vec![Vec::with_capacity(dof * states); np];
    for _ in 0..states {
        let mut draw = |scale: f64| -> Vec<f64> { (0..dof).map(|_| scale * rng.next()).collect() };
        let (q, qd, qdd) = (draw(std::f64::consts::PI), draw(2.0), draw(4.0));
        let gravity: Vec<f64> = if layout.floating { (0..3).map(|_| 9.81 * rng.next()).collect() } else { Vec::new() };
        let v = eval.eval(graph, &Env { q: &q, qd: &qd, qdd: &qdd, gravity: &gravity, ..Env::default() });
        for i in 0..dof {
            for (k, col) in cols.iter_mut().enumerate() {
                col.push(v[i * np + k]);
            }
        }
    }
    let norms: Vec<f64> = cols.iter().map(|c| dot(c, c).sqrt()).collect();
    let largest = norms.iter().cloned().fold(0.0, f64::max);
    // Gram-Schmidt over the columns in order of preference; r[k] is the kept column k's
    // coefficients on the orthonormal basis, so R is upper triangular.
    let mut kept: Vec<usize> = Vec::new();
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let mut r: Vec<Vec<f64>> = Vec::new();
    let mut dependent: Vec<(usize, Vec<f64>)> = Vec::new();
    let mut unidentifiable = Vec::new();
    for c in preference(layout) {
        if norms[c] <= ZERO * largest {
            unidentifiable.push(c);
            continue;
        }
        let mut v: Vec<f64> = cols[c].iter().map(|x| x / norms[c]).collect();
        let mut coef = vec![0.0; basis.len()];
        for _ in 0..2 {
            for (k, b) in basis.iter().enumerate() {
                let d = dot(b, &v);
                coef[k] += d;
                v.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
            }
        }
        let rest = dot(&v, &v).sqrt();
        if rest <= DEPENDENT {
            // Solve R beta = coef by back substitution; beta is on the scaled kept columns.
            // (Iterative refinement was tried: it changes nothing, as the dependency is exact
            // and the error is the rounding in W itself.)
            let mut beta = coef;
            for k in (0..beta.len()).rev() {
                for l in k + 1..beta.len() {
                    beta[k] -= r[l][k] * beta[l];
                }
                beta[k] /= r[k][k];
            }
            let beta: Vec<f64> = beta.iter().zip(&kept).map(|(b, &k)| b * norms[c] / norms[k]).collect();
            dependent.push((c, beta));
        } else {
            v.iter_mut().for_each(|x| *x /= rest);
            coef.push(rest);
            r.push(coef);
            basis.push(v);
            kept.push(c);
        }
    }
    let snapper = Snapper::new(lengths);
    let params = kept
        .iter()
        .enumerate()
        .map(|(b, &k)| {
            let mut terms = vec![(k, 1.0)];
            let mut coefficients = vec![String::new()];
            let mut name = names[k].clone();
            let mut grouped: Vec<(usize, f64)> = dependent
                .iter()
                .filter_map(|(d, beta)| beta.get(b).map(|&v| (*d, v)))
                .filter(|(_, v)| v.abs() > NEGLIGIBLE)
                .collect();
            grouped.sort_by_key(|(d, _)| *d);
            for (d, beta) in grouped {
                let (value, text) = snapper.snap(beta);
                coefficients.push(text.clone());
                let (sign, text) = match text.strip_prefix('-') {
                    Some(rest) => (" - ", rest.to_string()),
                    None => (" + ", text),
                };
                name.push_str(sign);
                name.push_str(&text);
                name.push_str(&names[d]);
                terms.push((d, value));
            }
            BaseParameter { terms, coefficients, name }
        })
        .collect();
    unidentifiable.sort();
    BaseParameters { kept, params, unidentifiable }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_snap_to_products_of_lengths() {
        let lengths = vec![("a2".to_string(), 0.4318), ("d3".to_string(), 0.15005)];
        let s = Snapper::new(&lengths);
        let snap = |b: f64, _: &[(String, f64)]| s.snap(b);
        assert_eq!(snap(1.0 + 1e-14, &lengths), (1.0, String::new()));
        assert_eq!(snap(-1.0, &lengths), (-1.0, "-".to_string()));
        assert_eq!(snap(0.4318 * 0.4318 * (1.0 + 1e-13), &lengths), (0.4318 * 0.4318, "a2^2*".to_string()));
        assert_eq!(snap(-2.0 * 0.4318 * 0.15005, &lengths), (-2.0 * 0.4318 * 0.15005, "-2*a2*d3*".to_string()));
        // Sums of squares, as parallel-axis terms accumulate.
        let three = vec![("a2".to_string(), 0.4318), ("a3".to_string(), 0.0203), ("d3".to_string(), 0.15005)];
        let s3 = Snapper::new(&three);
        let c = 0.4318f64 * 0.4318 - 0.15005 * 0.15005 + 0.0203 * 0.0203;
        assert_eq!(s3.snap(-c).1, "-(a2^2 + a3^2 - d3^2)*");
        // A negative length: its coefficient is written as the length, not as minus it.
        let negative = vec![("y3".to_string(), -0.1197), ("z3".to_string(), 0.425)];
        let sn = Snapper::new(&negative);
        assert_eq!(sn.snap(-0.1197), (-0.1197, "y3*".to_string()));
        assert_eq!(sn.snap(0.1197 * 0.425), (0.1197 * 0.425, "-y3*z3*".to_string()));
        // Not one of those: kept as computed, written in six digits.
        assert_eq!(snap(0.123456789, &lengths), (0.123456789, "0.123457*".to_string()));
    }
}
