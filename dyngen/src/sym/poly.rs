//! Expanded polynomial forms, for reading equations and for exact dependency sets.
//!
//! An expression over sin/cos atoms is expanded into a sum of monomials and reduced with
//! cos^2 q = 1 - sin^2 q until every cosine appears at most to the first power. That form
//! is unique (the functions s^n and c s^n are linearly independent), so a joint is absent
//! from it exactly when the expression does not depend on it. For display, products that
//! form angle sums are then folded: `s2 c3 + c2 s3 = s23`, `c2 c3 - s2 s3 = c23`.
//! Expansion stops at a size cap, beyond which callers fall back to the graph form.

use std::collections::BTreeMap;

use crate::sym::{Graph, Id, Mask, Node, Var};

/// A factor of a monomial.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Atom {
    /// A parameter of a symbolic model; first, so that a monomial reads `m2*l1*l2*c2`.
    Param(u16),
    /// `|p|` of a parameter of a symbolic model (a gear ratio's size).
    AbsParam(u16),
    /// sin of the sum of the angles of the joints in the mask.
    Sin(Mask),
    /// cos of the sum of the angles of the joints in the mask.
    Cos(Mask),
    /// q_j (prismatic joints).
    Q(u8),
    /// qd_j.
    Qd(u8),
    /// qdd_j.
    Qdd(u8),
    /// tau_j.
    Tau(u8),
    /// `[qd_j > 0]` (an Iverson bracket).
    Forward(u8),
    /// `[qd_j < 0]`.
    Backward(u8),
    /// An external wrench's component ([`Var::Wrench`]).
    Wrench(u8, u8),
    /// Gravity in the base frame ([`Var::Gravity`]).
    Gravity(u8),
    /// An entry of a floating base's orientation ([`Var::Rotation`]).
    Rotation(u8),
}

/// A monomial: atoms with powers, sorted.
pub type Mono = Vec<(Atom, u32)>;

/// A sum of monomials with coefficients.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Poly {
    /// Terms; the empty monomial is the constant.
    pub terms: BTreeMap<Mono, f64>,
}

/// Coefficient sums this small relative to their parts are exact cancellations.
const CANCELLATION: f64 = 1e-13;

impl Poly {
    fn constant(c: f64) -> Poly {
        let mut terms = BTreeMap::new();
        if c != 0.0 {
            terms.insert(Vec::new(), c);
        }
        Poly { terms }
    }

    fn atom(a: Atom) -> Poly {
        Poly { terms: BTreeMap::from([(vec![(a, 1)], 1.0)]) }
    }

    /// Sums with coefficients, snapping exact cancellations to zero.
    fn linear(parts: &[(&Poly, f64)]) -> Poly {
        let mut acc: BTreeMap<Mono, (f64, f64)> = BTreeMap::new();
        for (p, c) in parts {
            for (m, v) in &p.terms {
                let e = acc.entry(m.clone()).or_insert((0.0, 0.0));
                e.0 += c * v;
                e.1 += (c * v).abs();
            }
        }
        let terms =
            acc.into_iter().filter(|(_, (s, mag))| s.abs() > CANCELLATION * mag).map(|(m, (s, _))| (m, s)).collect();
        Poly { terms }
    }

    fn mul(&self, other: &Poly) -> Poly {
        let mut acc: BTreeMap<Mono, (f64, f64)> = BTreeMap::new();
        for (ma, a) in &self.terms {
            for (mb, b) in &other.terms {
                for (m, c) in reduce(merge(ma, mb)) {
                    let e = acc.entry(m).or_insert((0.0, 0.0));
                    e.0 += a * b * c;
                    e.1 += (a * b * c).abs();
                }
            }
        }
        let terms =
            acc.into_iter().filter(|(_, (s, mag))| s.abs() > CANCELLATION * mag).map(|(m, (s, _))| (m, s)).collect();
        Poly { terms }
    }

    /// The joints this polynomial depends on (bit j for q_j).
    pub fn deps(&self) -> Mask {
        let mut mask = 0;
        for m in self.terms.keys() {
            for (a, _) in m {
                mask |= match a {
                    Atom::Sin(s) | Atom::Cos(s) => *s,
                    Atom::Q(j) => 1 << j,
                    _ => 0,
                };
            }
        }
        mask
    }

    /// Folds angle sums for display: `F s_A c_B + F c_A s_B = F s_(A+B)` and
    /// `F c_A c_B - F s_A s_B = F c_(A+B)`, for disjoint joint sets A, B.
    pub fn fold_angle_sums(&mut self) {
        loop {
            let mut found = None;
            'search: for (m, &coef) in &self.terms {
                for (x, &(ax, px)) in m.iter().enumerate() {
                    for (y, &(ay, py)) in m.iter().enumerate() {
                        if x == y || px != 1 || py != 1 {
                            continue;
                        }
                        let (a, b, sign, out) = match (ax, ay) {
                            (Atom::Sin(a), Atom::Cos(b)) if a & b == 0 => (a, b, 1.0, Atom::Sin(a | b)),
                            (Atom::Cos(a), Atom::Cos(b)) if a & b == 0 && a < b => (a, b, -1.0, Atom::Cos(a | b)),
                            _ => continue,
                        };
                        let partner_atoms = match out {
                            Atom::Sin(_) => (Atom::Cos(a), Atom::Sin(b)),
                            _ => (Atom::Sin(a), Atom::Sin(b)),
                        };
                        let mut rest: Mono =
                            m.iter().enumerate().filter(|(k, _)| *k != x && *k != y).map(|(_, f)| *f).collect();
                        let partner = sorted_with(&rest, &[partner_atoms.0, partner_atoms.1]);
                        if let Some(&pc) = self.terms.get(&partner) {
                            if (pc - sign * coef).abs() <= 1e-12 * coef.abs() {
                                rest = sorted_with(&rest, &[out]);
                                found = Some((m.clone(), partner, rest, coef));
                                break 'search;
                            }
                        }
                    }
                }
            }
            let Some((m, partner, folded, coef)) = found else { return };
            self.terms.remove(&m);
            self.terms.remove(&partner);
            *self.terms.entry(folded).or_insert(0.0) += coef;
        }
    }
}

fn sorted_with(rest: &Mono, add: &[Atom]) -> Mono {
    let mut m = rest.clone();
    for a in add {
        match m.iter_mut().find(|(b, _)| b == a) {
            Some(e) => e.1 += 1,
            None => m.push((*a, 1)),
        }
    }
    m.sort();
    m
}

fn merge(a: &Mono, b: &Mono) -> Mono {
    let mut m = a.clone();
    for (atom, p) in b {
        match m.iter_mut().find(|(x, _)| x == atom) {
            Some(e) => e.1 += p,
            None => m.push((*atom, *p)),
        }
    }
    m.sort();
    m
}

/// Rewrites c^k (k >= 2) as c^(k-2) (1 - s^2) until every cosine has power <= 1.
fn reduce(m: Mono) -> Vec<(Mono, f64)> {
    let mut out = Vec::new();
    let mut work = vec![(m, 1.0)];
    while let Some((m, c)) = work.pop() {
        let Some(k) = m.iter().position(|(a, p)| matches!(a, Atom::Cos(_)) && *p >= 2) else {
            out.push((m, c));
            continue;
        };
        let Atom::Cos(mask) = m[k].0 else { unreachable!() };
        let mut lower = m.clone();
        lower[k].1 -= 2;
        lower.retain(|(_, p)| *p > 0);
        work.push((lower.clone(), c));
        work.push((sorted_with(&lower, &[Atom::Sin(mask), Atom::Sin(mask)]), -c));
    }
    out
}

/// Expands `roots`, giving `None` for any whose expansion exceeds `cap` terms (or that
/// contains an operation with no polynomial form, such as a division).
pub fn expand(g: &Graph, roots: &[Id], cap: usize) -> Vec<Option<Poly>> {
    let order = g.reachable(roots);
    let mut memo: Vec<Option<Option<Poly>>> = vec![None; g.len()];
    for &id in &order {
        let get = |memo: &Vec<Option<Option<Poly>>>, c: Id| memo[c.index()].clone().flatten();
        let p: Option<Poly> = match g.node(id) {
            Node::Const(c) => Some(Poly::constant(c.get())),
            Node::Var(v) => Some(Poly::atom(match *v {
                Var::Sin(j) => Atom::Sin(1 << j),
                Var::Cos(j) => Atom::Cos(1 << j),
                Var::Q(j) => Atom::Q(j),
                Var::Qd(j) => Atom::Qd(j),
                Var::Qdd(j) => Atom::Qdd(j),
                Var::Tau(j) => Atom::Tau(j),
                Var::Param(k) => Atom::Param(k),
                Var::Wrench(f, k) => Atom::Wrench(f, k),
                Var::Gravity(k) => Atom::Gravity(k),
                Var::Rotation(k) => Atom::Rotation(k),
            })),
            Node::Add(terms, k) => {
                let parts: Option<Vec<(Poly, f64)>> =
                    terms.iter().map(|(t, c)| get(&memo, *t).map(|p| (p, c.get()))).collect();
                parts.map(|parts| {
                    let k = Poly::constant(k.get());
                    let mut refs: Vec<(&Poly, f64)> = parts.iter().map(|(p, c)| (p, *c)).collect();
                    refs.push((&k, 1.0));
                    Poly::linear(&refs)
                })
            }
            Node::Mul(factors, k) => {
                let mut acc = Some(Poly::constant(k.get()));
                for (f, p) in factors.iter() {
                    for _ in 0..*p {
                        acc = match (acc, get(&memo, *f)) {
                            (Some(a), Some(b))
                                if a.terms.len().saturating_mul(b.terms.len()) <= cap.saturating_mul(4) =>
                            {
                                Some(a.mul(&b))
                            }
                            _ => None,
                        };
                    }
                }
                acc
            }
            Node::Coulomb(x, plus, minus) => match g.node(*x) {
                Node::Var(Var::Qd(j)) => {
                    let (f, b) = (Poly::atom(Atom::Forward(*j)), Poly::atom(Atom::Backward(*j)));
                    Some(Poly::linear(&[(&f, plus.get()), (&b, minus.get())]))
                }
                _ => None,
            },
            Node::Abs(x) => match g.node(*x) {
                Node::Var(Var::Param(k)) => Some(Poly::atom(Atom::AbsParam(*k))),
                _ => None,
            },
            Node::Inv(_) | Node::Tanh(_) | Node::Sin(_) | Node::Cos(_) => None,
        };
        memo[id.index()] = Some(p.filter(|p| p.terms.len() <= cap));
    }
    roots.iter().map(|r| memo[r.index()].clone().flatten()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduction_and_angle_sums() {
        let mut g = Graph::new(vec![0.0; 3]);
        let (s1, c1) = (g.var(Var::Sin(1)), g.var(Var::Cos(1)));
        let (s2, c2) = (g.var(Var::Sin(2)), g.var(Var::Cos(2)));
        // (c1 c2 - s1 s2)^2 + (s1 c2 + c1 s2)^2 = 1
        let cc = g.product([c1, c2]);
        let ss = g.product([s1, s2]);
        let sc = g.product([s1, c2]);
        let cs = g.product([c1, s2]);
        let c12 = g.sub(cc, ss);
        let s12 = g.add(sc, cs);
        let one = g.in_mode(crate::sym::Mode::CANONICAL.expanding(0), |g| {
            let a = g.mul(c12, c12);
            let b = g.mul(s12, s12);
            g.add(a, b)
        });
        let p = expand(&g, &[one, s12, c12], 1000);
        assert_eq!(p[0].as_ref().unwrap().terms, BTreeMap::from([(vec![], 1.0)]));
        assert_eq!(p[0].as_ref().unwrap().deps(), 0, "the dependency on q1, q2 cancels exactly");
        let mut s = p[1].clone().unwrap();
        s.fold_angle_sums();
        assert_eq!(s.terms, BTreeMap::from([(vec![(Atom::Sin(0b110), 1)], 1.0)]));
        let mut c = p[2].clone().unwrap();
        c.fold_angle_sums();
        assert_eq!(c.terms, BTreeMap::from([(vec![(Atom::Cos(0b110), 1)], 1.0)]));
    }
}
