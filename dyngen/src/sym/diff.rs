//! Memoised differentiation: with respect to a joint position q_j, and along the joint
//! velocities (the rate `sum_j qd_j de/dq_j` of an expression's dependence on q).

use super::{Graph, Id, Node, Var};

/// What an expression is differentiated with respect to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrt {
    /// A joint position q_j.
    Q(u8),
    /// A joint velocity qd_j.
    Qd(u8),
}

impl Graph {
    /// `d expr / d q_j`, memoised per (node, joint). Nodes that do not depend on q_j
    /// are never visited.
    pub fn diff(&mut self, root: Id, joint: u8) -> Id {
        self.derivative(root, Wrt::Q(joint))
    }

    /// `d expr / d qd_j`, memoised the same way. Coulomb friction's derivative is 0: it is
    /// piecewise constant in the velocity (and not differentiable at 0).
    pub fn diff_qd(&mut self, root: Id, joint: u8) -> Id {
        self.derivative(root, Wrt::Qd(joint))
    }

    /// Whether `id` depends on what `wrt` names.
    fn depends(&self, id: Id, wrt: Wrt) -> bool {
        match wrt {
            Wrt::Q(j) => self.deps(id) & (1 << j) != 0,
            Wrt::Qd(j) => self.velocity_deps(id) & (1 << j) != 0,
        }
    }

    /// The derivative of `root`, built over the sub-graph that depends on `wrt`, children
    /// first, in the graph's current mode.
    fn derivative(&mut self, root: Id, wrt: Wrt) -> Id {
        if !self.depends(root, wrt) {
            return self.zero();
        }
        if let Some(&d) = self.diff_memo.get(&(root, wrt)) {
            return d;
        }
        let mut todo = Vec::new();
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![root];
        while let Some(id) = stack.pop() {
            if !self.depends(id, wrt) || self.diff_memo.contains_key(&(id, wrt)) || !seen.insert(id) {
                continue;
            }
            todo.push(id);
            stack.extend(super::children(self.node(id)));
        }
        todo.sort();
        for id in todo {
            let d = self.diff_node(id, wrt);
            self.diff_memo.insert((id, wrt), d);
        }
        self.diff_memo[&(root, wrt)]
    }

    /// The expressions `roots` with each input `v` for which `by(v)` is `Some(e)` replaced by
    /// `e`, rebuilt in the graph's current mode; what does not depend on a replaced input is
    /// kept as it is.
    pub fn substitute(&mut self, roots: &[Id], by: impl Fn(Var) -> Option<Id>) -> Vec<Id> {
        let mut todo = Vec::new();
        let mut seen = std::collections::HashSet::new();
        let mut stack = roots.to_vec();
        while let Some(id) = stack.pop() {
            if seen.insert(id) {
                todo.push(id);
                stack.extend(super::children(self.node(id)));
            }
        }
        todo.sort();
        let mut new: std::collections::HashMap<Id, Id> = std::collections::HashMap::new();
        for id in todo {
            let node = self.node(id).clone();
            let changed = super::children(&node).any(|c| new[&c] != c);
            let rebuilt = match node {
                Node::Var(v) => by(v).unwrap_or(id),
                _ if !changed => id,
                Node::Const(_) => id,
                Node::Add(terms, k) => {
                    let terms: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (new[t], c.get())).collect();
                    self.linear(terms, k.get())
                }
                Node::Mul(factors, k) => {
                    let items: Vec<Id> =
                        factors.iter().flat_map(|&(f, p)| std::iter::repeat_n(new[&f], p as usize)).collect();
                    let product = self.product(items);
                    self.scale(product, k.get())
                }
                Node::Inv(x) => self.inv(new[&x]),
                Node::Coulomb(x, plus, minus) => self.coulomb(new[&x], plus.get(), minus.get()),
                Node::Tanh(x) => self.tanh(new[&x]),
                Node::Abs(x) => self.abs(new[&x]),
                Node::Sin(x) => self.sin(new[&x]),
                Node::Cos(x) => self.cos(new[&x]),
            };
            new.insert(id, rebuilt);
        }
        roots.iter().map(|r| new[r]).collect()
    }

    /// `sum_j qd_j de/dq_j`: how fast an expression of q changes when q moves with velocity
    /// qd (the velocities in it held fixed), memoised per node. For an expression of q alone,
    /// such as D(q), it is the time derivative. Nodes that depend on no q are never visited.
    pub fn rate(&mut self, root: Id) -> Id {
        if self.deps(root) == 0 {
            return self.zero();
        }
        if let Some(&d) = self.rate_memo.get(&root) {
            return d;
        }
        let mut todo = Vec::new();
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![root];
        while let Some(id) = stack.pop() {
            if self.deps(id) == 0 || self.rate_memo.contains_key(&id) || !seen.insert(id) {
                continue;
            }
            todo.push(id);
            stack.extend(super::children(self.node(id)));
        }
        todo.sort();
        for id in todo {
            let d = self.rate_node(id);
            self.rate_memo.insert(id, d);
        }
        self.rate_memo[&root]
    }

    fn rate_of(&self, id: Id) -> Id {
        if self.deps(id) == 0 { self.zero() } else { self.rate_memo[&id] }
    }

    fn rate_node(&mut self, id: Id) -> Id {
        match self.node(id).clone() {
            Node::Const(_) | Node::Coulomb(..) => self.zero(),
            Node::Var(v) => match v {
                Var::Q(j) => self.var(Var::Qd(j)),
                Var::Sin(j) => {
                    let (c, qd) = (self.var(Var::Cos(j)), self.var(Var::Qd(j)));
                    self.mul(c, qd)
                }
                Var::Cos(j) => {
                    let (s, qd) = (self.var(Var::Sin(j)), self.var(Var::Qd(j)));
                    let sq = self.mul(s, qd);
                    self.neg(sq)
                }
                _ => self.zero(),
            },
            Node::Add(terms, _) => {
                let parts: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (self.rate_of(*t), c.get())).collect();
                self.linear(parts, 0.0)
            }
            Node::Mul(factors, coef) => {
                let mut parts = Vec::new();
                for (k, &(f, p)) in factors.iter().enumerate() {
                    let df = self.rate_of(f);
                    if df == self.zero() {
                        continue;
                    }
                    let mut items = vec![df];
                    for (l, &(g, q)) in factors.iter().enumerate() {
                        let q = if l == k { q - 1 } else { q };
                        items.extend(std::iter::repeat_n(g, q as usize));
                    }
                    let term = self.product(items);
                    parts.push((term, coef.get() * f64::from(p)));
                }
                self.linear(parts, 0.0)
            }
            Node::Inv(x) => {
                let dx = self.rate_of(x);
                let sq = self.product([id, id, dx]);
                self.neg(sq)
            }
            Node::Tanh(x) => {
                let dx = self.rate_of(x);
                self.tanh_chain(id, dx)
            }
            Node::Abs(x) => {
                let dx = self.rate_of(x);
                self.abs_chain(x, dx)
            }
            Node::Sin(x) | Node::Cos(x) => {
                let dx = self.rate_of(x);
                self.trig_chain(id, x, dx)
            }
        }
    }

    fn d_of(&self, id: Id, wrt: Wrt) -> Id {
        if self.depends(id, wrt) { self.diff_memo[&(id, wrt)] } else { self.zero() }
    }

    fn diff_node(&mut self, id: Id, wrt: Wrt) -> Id {
        match self.node(id).clone() {
            Node::Const(_) | Node::Coulomb(..) => self.zero(),
            Node::Var(v) => match (v, wrt) {
                (Var::Q(j), Wrt::Q(k)) | (Var::Qd(j), Wrt::Qd(k)) if j == k => self.one(),
                (Var::Sin(j), Wrt::Q(k)) if j == k => self.var(Var::Cos(j)),
                (Var::Cos(j), Wrt::Q(k)) if j == k => {
                    let s = self.var(Var::Sin(j));
                    self.neg(s)
                }
                _ => self.zero(),
            },
            Node::Add(terms, _) => {
                let parts: Vec<(Id, f64)> = terms.iter().map(|(t, c)| (self.d_of(*t, wrt), c.get())).collect();
                self.linear(parts, 0.0)
            }
            Node::Mul(factors, coef) => {
                let mut parts = Vec::new();
                for (k, &(f, p)) in factors.iter().enumerate() {
                    let df = self.d_of(f, wrt);
                    if df == self.zero() {
                        continue;
                    }
                    // p f^(p-1) df times the other factors.
                    let mut items = vec![df];
                    for (l, &(g, q)) in factors.iter().enumerate() {
                        let q = if l == k { q - 1 } else { q };
                        items.extend(std::iter::repeat_n(g, q as usize));
                    }
                    let term = self.product(items);
                    parts.push((term, coef.get() * f64::from(p)));
                }
                self.linear(parts, 0.0)
            }
            Node::Inv(x) => {
                let dx = self.d_of(x, wrt);
                let sq = self.product([id, id, dx]);
                self.neg(sq)
            }
            Node::Tanh(x) => {
                let dx = self.d_of(x, wrt);
                self.tanh_chain(id, dx)
            }
            Node::Abs(x) => {
                let dx = self.d_of(x, wrt);
                self.abs_chain(x, dx)
            }
            Node::Sin(x) | Node::Cos(x) => {
                let dx = self.d_of(x, wrt);
                self.trig_chain(id, x, dx)
            }
        }
    }

    /// `sign(x) dx`, the derivative of `|x|` (taken as 0 at x = 0).
    fn abs_chain(&mut self, x: Id, dx: Id) -> Id {
        let sign = self.coulomb(x, 1.0, -1.0);
        self.mul(sign, dx)
    }

    /// `(1 - t^2) dx`, the derivative of `t = tanh x`.
    /// `cos x dx` for `id = sin x`, `-sin x dx` for `id = cos x`.
    fn trig_chain(&mut self, id: Id, x: Id, dx: Id) -> Id {
        match self.node(id) {
            Node::Sin(_) => {
                let c = self.cos(x);
                self.mul(c, dx)
            }
            _ => {
                let s = self.sin(x);
                let slope = self.neg(s);
                self.mul(slope, dx)
            }
        }
    }

    fn tanh_chain(&mut self, t: Id, dx: Id) -> Id {
        let sq = self.product([t, t]);
        let slope = self.linear([(sq, -1.0)], 1.0);
        self.mul(slope, dx)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Env, Evaluator};
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let mut g = Graph::new(vec![0.3, 0.0]);
        let s0 = g.var(Var::Sin(0));
        let c0 = g.var(Var::Cos(0));
        let q1 = g.var(Var::Q(1));
        let s0c0 = g.product([s0, c0, q1, q1]);
        let sum = g.linear([(s0c0, 2.0), (c0, -1.5)], 0.5);
        let inv = g.inv(sum);
        let e = g.product([inv, s0, q1]);
        let d0 = g.diff(e, 0);
        let d1 = g.diff(e, 1);
        assert_eq!(g.diff(e, 0), d0, "memoised");
        let ev = Evaluator::new(&g, &[e, d0, d1]);
        let at = |q: [f64; 2]| ev.eval(&g, &Env::positions(&q))[0];
        let q = [0.7, -1.3];
        let v = ev.eval(&g, &Env::positions(&q));
        let h = 1e-6;
        let fd0 = (at([q[0] + h, q[1]]) - at([q[0] - h, q[1]])) / (2.0 * h);
        let fd1 = (at([q[0], q[1] + h]) - at([q[0], q[1] - h])) / (2.0 * h);
        assert!((v[1] - fd0).abs() < 1e-6, "{} vs {}", v[1], fd0);
        assert!((v[2] - fd1).abs() < 1e-6, "{} vs {}", v[2], fd1);
        let dd1 = g.diff(d1, 1);
        assert_ne!(dd1, g.zero(), "q1 appears squared, so its second derivative is not zero");
        let c = g.constant(4.0);
        assert_eq!(g.diff(c, 0), g.zero());
    }

    #[test]
    fn velocity_derivatives_and_substitution() {
        // e = qd0^2 s1 + 3 qd0 qd1 + coulomb(qd1) + qdd0 q1: de/dqd0 = 2 qd0 s1 + 3 qd1,
        // de/dqd1 = 3 qd0 (Coulomb is piecewise constant), and qdd0 replaced by qd1 q0.
        let mut g = Graph::new(vec![0.0, 0.0]);
        let (qd0, qd1, s1, q0, q1) =
            (g.var(Var::Qd(0)), g.var(Var::Qd(1)), g.var(Var::Sin(1)), g.var(Var::Q(0)), g.var(Var::Q(1)));
        let qdd0 = g.var(Var::Qdd(0));
        let a = g.product([qd0, qd0, s1]);
        let b = g.product([qd0, qd1]);
        let c = g.coulomb(qd1, 0.5, -0.5);
        let d = g.product([qdd0, q1]);
        let e = g.linear([(a, 1.0), (b, 3.0), (c, 1.0), (d, 1.0)], 0.0);
        let (d0, d1) = (g.diff_qd(e, 0), g.diff_qd(e, 1));
        assert_eq!(g.diff_qd(s1, 0), g.zero(), "no velocity in it");
        let replaced = g.substitute(&[e, a], |v| (v == Var::Qdd(0)).then_some(b));
        assert_eq!(replaced[1], a, "what does not read qdd0 is kept");
        let x = g.product([qd1, q0]);
        let sub = g.substitute(&[e], |v| (v == Var::Qdd(0)).then_some(x))[0];
        let ev = Evaluator::new(&g, &[d0, d1, sub, e]);
        let (q, qd, qdd) = ([0.4, -0.9], [1.3, -0.7], [2.5, 0.0]);
        let v = ev.eval(&g, &Env { q: &q, qd: &qd, qdd: &qdd, ..Env::default() });
        let s = q[1].sin();
        assert!((v[0] - (2.0 * qd[0] * s + 3.0 * qd[1])).abs() < 1e-14, "{v:?}");
        assert!((v[1] - 3.0 * qd[0]).abs() < 1e-14, "{v:?}");
        let expected = v[3] - qdd[0] * q[1] + qd[1] * q[0] * q[1];
        assert!((v[2] - expected).abs() < 1e-14, "{v:?}");
    }

    #[test]
    fn the_rate_is_the_derivative_along_the_velocities() {
        // e(q) = s0 c1^2 / (2 + q1), whose rate is sum_j qd_j de/dq_j.
        let mut g = Graph::new(vec![0.3, -0.2]);
        let (s0, c1, q1) = (g.var(Var::Sin(0)), g.var(Var::Cos(1)), g.var(Var::Q(1)));
        let den = g.linear([(q1, 1.0)], 2.0);
        let inv = g.inv(den);
        let e = g.product([s0, c1, c1, inv]);
        let rate = g.rate(e);
        assert_eq!(g.rate(e), rate, "memoised");
        let (d0, d1) = (g.diff(e, 0), g.diff(e, 1));
        let ev = Evaluator::new(&g, &[rate, d0, d1]);
        let (q, qd) = ([0.7, -1.3], [0.4, 1.9]);
        let v = ev.eval(&g, &Env { q: &q, qd: &qd, ..Env::default() });
        assert!((v[0] - (qd[0] * v[1] + qd[1] * v[2])).abs() < 1e-14, "{v:?}");
        let k = g.constant(3.0);
        assert_eq!(g.rate(k), g.zero());
    }

    #[test]
    fn tanh_derivatives_match_finite_differences() {
        // e = qd0 tanh(s0 + 3 qd0): de/dq0, de/dqd0 and the rate against central differences.
        let mut g = Graph::new(vec![0.0]);
        let (s0, qd0) = (g.var(Var::Sin(0)), g.var(Var::Qd(0)));
        let x = g.linear([(s0, 1.0), (qd0, 3.0)], 0.0);
        let t = g.tanh(x);
        let e = g.mul(qd0, t);
        let (dq, dqd, rate) = (g.diff(e, 0), g.diff_qd(e, 0), g.rate(e));
        let zero = g.zero();
        assert_eq!(g.tanh(zero), zero);
        let ev = Evaluator::new(&g, &[e, dq, dqd, rate]);
        let at = |q: f64, qd: f64| ev.eval(&g, &Env { q: &[q], qd: &[qd], ..Env::default() });
        let (q, qd, h) = (0.4, -0.3, 1e-6);
        let v = at(q, qd);
        assert!((v[0] - qd * (q.sin() + 3.0 * qd).tanh()).abs() < 1e-15);
        let fq = (at(q + h, qd)[0] - at(q - h, qd)[0]) / (2.0 * h);
        let fqd = (at(q, qd + h)[0] - at(q, qd - h)[0]) / (2.0 * h);
        assert!((v[1] - fq).abs() < 1e-8 && (v[2] - fqd).abs() < 1e-8, "{v:?} vs {fq}, {fqd}");
        assert!((v[3] - qd * v[1]).abs() < 1e-15, "the rate is qd de/dq");
    }
}
