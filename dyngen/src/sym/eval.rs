//! Numeric evaluation of a graph, for tests and for checks at generation time.

use super::{Graph, Id, Node, Var};

/// Values of the inputs.
#[derive(Clone, Debug, Default)]
pub struct Env<'a> {
    /// Joint positions.
    pub q: &'a [f64],
    /// Joint velocities.
    pub qd: &'a [f64],
    /// Joint accelerations.
    pub qdd: &'a [f64],
    /// Joint torques.
    pub tau: &'a [f64],
    /// Parameter values, for a symbolic model.
    pub params: &'a [f64],
    /// External wrenches, six per frame (force then torque), the tip's alone on a chain.
    pub wrenches: &'a [f64],
    /// Gravity in the base frame, for a floating base.
    pub gravity: &'a [f64],
    /// A floating base's orientation R, row-major (nine entries).
    pub rotation: &'a [f64],
}

impl<'a> Env<'a> {
    /// Only positions.
    pub fn positions(q: &'a [f64]) -> Env<'a> {
        Env { q, ..Env::default() }
    }
}

/// Evaluates a fixed set of roots, visiting only the nodes they reach.
#[derive(Clone, Debug)]
pub struct Evaluator {
    order: Vec<Id>,
    roots: Vec<Id>,
}

impl Evaluator {
    /// Prepares the evaluation of `roots`.
    pub fn new(graph: &Graph, roots: &[Id]) -> Evaluator {
        Evaluator { order: graph.reachable(roots), roots: roots.to_vec() }
    }

    /// The roots' values. Missing inputs read as 0.
    pub fn eval(&self, graph: &Graph, env: &Env<'_>) -> Vec<f64> {
        let get = |v: &[f64], j: u8| v.get(j as usize).copied().unwrap_or(0.0);
        let mut values = vec![0.0; self.order.last().map_or(0, |id| id.index() + 1)];
        for &id in &self.order {
            let v = match graph.node(id) {
                Node::Const(c) => c.get(),
                Node::Var(var) => match *var {
                    Var::Q(j) => get(env.q, j),
                    Var::Qd(j) => get(env.qd, j),
                    Var::Qdd(j) => get(env.qdd, j),
                    Var::Tau(j) => get(env.tau, j),
                    Var::Param(k) => env.params.get(k as usize).copied().unwrap_or(0.0),
                    Var::Gravity(k) => env.gravity.get(usize::from(k)).copied().unwrap_or(0.0),
                    Var::Rotation(k) => env.rotation.get(usize::from(k)).copied().unwrap_or(0.0),
                    Var::Wrench(f, k) => {
                        let at =
                            if f == crate::sym::TIP { usize::from(k) } else { 6 * usize::from(f) + usize::from(k) };
                        env.wrenches.get(at).copied().unwrap_or(0.0)
                    }
                    Var::Sin(j) => (get(env.q, j) + graph.angle_offset(j)).sin(),
                    Var::Cos(j) => (get(env.q, j) + graph.angle_offset(j)).cos(),
                },
                Node::Add(terms, k) => terms.iter().fold(k.get(), |acc, (t, c)| acc + c.get() * values[t.index()]),
                Node::Mul(factors, k) => {
                    factors.iter().fold(k.get(), |acc, (f, p)| acc * values[f.index()].powi(*p as i32))
                }
                Node::Inv(x) => 1.0 / values[x.index()],
                Node::Tanh(x) => values[x.index()].tanh(),
                Node::Abs(x) => values[x.index()].abs(),
                Node::Sin(x) => values[x.index()].sin(),
                Node::Cos(x) => values[x.index()].cos(),
                Node::Coulomb(x, plus, minus) => {
                    let x = values[x.index()];
                    if x > 0.0 {
                        plus.get()
                    } else if x < 0.0 {
                        minus.get()
                    } else {
                        0.0
                    }
                }
            };
            values[id.index()] = v;
        }
        self.roots.iter().map(|r| values[r.index()]).collect()
    }
}
