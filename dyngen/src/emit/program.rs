//! Scheduling a function's expressions as straight-line code: which nodes get a `let`,
//! which are written inline, and which sin/cos pairs are needed.

use crate::sym::{Graph, Id, Node, Var, children};

/// A node shared by two or more parents, or nested deeper than this, gets its own `let`.
/// So does every result under [`Roots::Bound`], where it is computed.
const MAX_INLINE_DEPTH: u32 = 10;

/// The plan for one function body.
#[derive(Clone, Debug)]
pub struct Schedule {
    /// Nodes bound by `let`, children first.
    pub bound: Vec<Id>,
    /// Whether a node is bound, indexed by node id.
    pub is_bound: Vec<bool>,
    /// Joints whose atoms are used, ascending, with whether sin and cos are each used.
    pub atoms: Vec<(u8, bool, bool)>,
    /// Positions, velocities, accelerations, torques read (bit j for joint j).
    pub reads: [u64; 4],
    /// Whether any standard parameter `p[k]` is read.
    pub reads_params: bool,
    /// Whether any external wrench `w` is read.
    pub reads_wrenches: bool,
    /// Whether it reads gravity in the base frame (a floating base's `Var::Gravity`).
    pub reads_gravity: bool,
    /// Whether it reads the base's orientation (`Var::Rotation`).
    pub reads_rotation: bool,
    /// Longest chain of operations from the inputs to each node, indexed by node id: about the
    /// latency of the batched sine and cosine for those atoms, one more per operation above.
    pub latency: Vec<u32>,
}

/// The depth given to sine and cosine atoms in [`Schedule::latency`].
const SIN_COS_LATENCY: u32 = 12;

/// How a plan treats the roots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Roots {
    /// Each root is bound by a `let` of its own as soon as what it reads is computed, so that
    /// the function can store it into its output there (`rust::in_place`) rather than keep
    /// it, or every operand of it, alive until one array at the end.
    Bound,
    /// A root read once is written where it is read (printed equations: `V1 = ..`, not
    /// `V1 = t2`).
    Inline,
}

/// Plans the evaluation of `roots`.
pub fn schedule(g: &Graph, roots: &[Id], how: Roots) -> Schedule {
    let order = g.reachable(roots);
    let mut uses = vec![0u32; g.len()];
    for &id in &order {
        // A factor raised to a power is read once per multiplication.
        match g.node(id) {
            Node::Mul(fs, _) => {
                for (f, p) in fs.iter() {
                    uses[f.index()] += p;
                }
            }
            node => {
                for c in children(node) {
                    uses[c.index()] += 1;
                }
            }
        }
    }
    let mut is_root = vec![false; g.len()];
    for r in roots {
        uses[r.index()] += 1;
        is_root[r.index()] = how == Roots::Bound;
    }
    let mut is_bound = vec![false; g.len()];
    let mut depth = vec![0u32; g.len()];
    let mut latency = vec![0u32; g.len()];
    let mut bound = Vec::new();
    let mut atoms = Vec::new();
    let mut reads = [0u64; 4];
    let mut reads_params = false;
    let mut reads_wrenches = false;
    let mut reads_gravity = false;
    let mut reads_rotation = false;
    for &id in &order {
        match g.node(id) {
            Node::Const(_) => {}
            Node::Var(v) => match *v {
                Var::Sin(j) | Var::Cos(j) => {
                    let is_sin = matches!(v, Var::Sin(_));
                    match atoms.iter_mut().find(|(k, _, _)| *k == j) {
                        Some(entry) => {
                            entry.1 |= is_sin;
                            entry.2 |= !is_sin;
                        }
                        None => atoms.push((j, is_sin, !is_sin)),
                    }
                    reads[0] |= 1 << j;
                    latency[id.index()] = SIN_COS_LATENCY;
                }
                Var::Q(j) => reads[0] |= 1 << j,
                Var::Qd(j) => reads[1] |= 1 << j,
                Var::Qdd(j) => reads[2] |= 1 << j,
                Var::Tau(j) => reads[3] |= 1 << j,
                // Read by the runtime-parameter functions only.
                Var::Param(_) => reads_params = true,
                Var::Wrench(..) => reads_wrenches = true,
                // Computed from the orientation in the function's prologue.
                Var::Gravity(_) => reads_gravity = true,
                Var::Rotation(_) => reads_rotation = true,
            },
            node => {
                latency[id.index()] = 1 + children(node).map(|c| latency[c.index()]).max().unwrap_or(0);
                let d = 1 + children(node)
                    .map(|c| if is_bound[c.index()] { 0 } else { depth[c.index()] })
                    .max()
                    .unwrap_or(0);
                if uses[id.index()] > 1 || d > MAX_INLINE_DEPTH || is_root[id.index()] {
                    is_bound[id.index()] = true;
                    bound.push(id);
                } else {
                    depth[id.index()] = d;
                }
            }
        }
    }
    atoms.sort_unstable();
    Schedule { bound, is_bound, atoms, reads, reads_params, reads_wrenches, reads_gravity, reads_rotation, latency }
}

/// An estimate of the operations the code for `roots` takes, from the graph alone: one per
/// term joined into a sum, one per factor joined into a product, one per coefficient other
/// than +-1, one division per inverse, a sine and a cosine per joint angle. It ranks forms of
/// one output without writing them; the written count can differ by the odd negation.
pub fn estimate(g: &Graph, roots: &[Id]) -> u64 {
    g.reachable(roots).into_iter().map(|id| node_cost(g, id)).sum()
}

/// The operations one node of the graph takes, as [`estimate`] counts them.
fn node_cost(g: &Graph, id: Id) -> u64 {
    let scaled = |c: f64| u64::from(c.abs() != 1.0);
    match g.node(id) {
        Node::Const(_) => 0,
        Node::Var(Var::Sin(_) | Var::Cos(_)) => 1,
        Node::Var(_) => 0,
        Node::Add(terms, k) => {
            let joins = terms.len() as u64 - 1 + u64::from(k.get() != 0.0);
            joins + terms.iter().map(|(_, c)| scaled(c.get())).sum::<u64>()
        }
        Node::Mul(factors, k) => factors.iter().map(|(_, p)| u64::from(*p)).sum::<u64>() - 1 + scaled(k.get()),
        Node::Inv(_) => 1,
        Node::Coulomb(..) => 0,
        // An exponential and a division: about as dear as a sine and a cosine.
        Node::Tanh(_) => 2,
        Node::Abs(_) => 1,
        Node::Sin(_) | Node::Cos(_) => 1,
    }
}

/// The operations of `roots` ([`estimate`]'s count) shared out between `stages`, each a name
/// and the values that stage computes, in order: an operation belongs to the first stage
/// whose values need it, and what none needs to `rest`. The shares add up to
/// `estimate(g, roots)`.
pub fn estimate_by_stage(
    g: &Graph,
    roots: &[Id],
    stages: &[(&'static str, Vec<Id>)],
    rest: &'static str,
) -> Vec<(&'static str, u64)> {
    let mut open: std::collections::BTreeSet<Id> = g.reachable(roots).into_iter().collect();
    let mut out = Vec::with_capacity(stages.len() + 1);
    for (name, values) in stages {
        let share: u64 = g.reachable(values).into_iter().filter(|id| open.remove(id)).map(|id| node_cost(g, id)).sum();
        out.push((*name, share));
    }
    out.push((rest, open.into_iter().map(|id| node_cost(g, id)).sum()));
    out
}

/// Operation counts of emitted code.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ops {
    /// Additions.
    pub add: u32,
    /// Subtractions.
    pub sub: u32,
    /// Multiplications.
    pub mul: u32,
    /// Divisions.
    pub div: u32,
    /// Negations.
    pub neg: u32,
    /// Sines.
    pub sin: u32,
    /// Cosines.
    pub cos: u32,
    /// Square roots.
    pub sqrt: u32,
    /// Hyperbolic tangents (Coulomb friction's smooth form).
    pub tanh: u32,
    /// Sines and cosines of expressions rather than of a coordinate (a coupled joint's
    /// `sin(m q)`), each also counted in `sin` or `cos`.
    pub trig: u32,
    /// Multiply-adds emitted as `fma(a, b, c)`: each is also counted as one `mul` and one
    /// `add` or `sub`, so the other counts stay the literature's.
    pub fma: u32,
}

impl Ops {
    /// All arithmetic operations together.
    pub fn total(&self) -> u32 {
        self.add + self.sub + self.mul + self.div + self.neg + self.sin + self.cos + self.sqrt + self.tanh
    }
}

impl std::fmt::Display for Ops {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} add, {} sub, {} mul, {} div, {} neg, {} sin, {} cos, {} sqrt ({} of the muls fused into fma)",
            self.add, self.sub, self.mul, self.div, self.neg, self.sin, self.cos, self.sqrt, self.fma
        )?;
        if self.tanh != 0 {
            write!(f, ", {} tanh", self.tanh)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sym::Mode;

    #[test]
    fn shared_nodes_are_bound_and_inputs_recorded() {
        // r1 = (s1 + q2) qd1, r2 = (s1 + q2) qdd2: the sum is read twice, so it is bound; the
        // products are results, bound after it in the order they are computed.
        let mut g = Graph::new(vec![0.0; 2]);
        let (s1, q2, qd1, qdd2) = (g.var(Var::Sin(0)), g.var(Var::Q(1)), g.var(Var::Qd(0)), g.var(Var::Qdd(1)));
        let sum = g.in_mode(Mode::RECURSIVE, |g| g.add(s1, q2));
        let (r1, r2) = g.in_mode(Mode::RECURSIVE, |g| (g.mul(sum, qd1), g.mul(sum, qdd2)));
        let plan = schedule(&g, &[r1, r2], Roots::Bound);
        assert_eq!(plan.bound, vec![sum, r1, r2]);
        // A product read once inside another stays inline.
        let inner = g.in_mode(Mode::RECURSIVE, |g| g.mul(q2, qd1));
        let outer = g.in_mode(Mode::RECURSIVE, |g| g.add(inner, s1));
        assert_eq!(schedule(&g, &[outer], Roots::Bound).bound, vec![outer]);
        // Printed, a result read once is written in place.
        assert_eq!(schedule(&g, &[r1, r2], Roots::Inline).bound, vec![sum]);
        assert_eq!(plan.atoms, vec![(0, true, false)], "the sine of joint 1 only");
        assert_eq!(plan.reads, [0b11, 0b01, 0b10, 0], "q1 (through s1) and q2; qd1; qdd2");
        assert_eq!(plan.latency[sum.index()], SIN_COS_LATENCY + 1);
        assert_eq!(plan.latency[r1.index()], SIN_COS_LATENCY + 2);
        // One join for the sum, one for each product; the sine once.
        assert_eq!(estimate(&g, &[r1, r2]), 3 + 1);
        // By stage: the sum (and the sine under it) first, the products after; a stage whose
        // values the first one already computed adds nothing.
        let stages = [("sum", vec![sum]), ("again", vec![sum, s1])];
        assert_eq!(estimate_by_stage(&g, &[r1, r2], &stages, "rest"), [("sum", 2), ("again", 0), ("rest", 2)]);
        // Values the roots do not need are not counted.
        let unused = g.in_mode(Mode::RECURSIVE, |g| g.mul(q2, qd1));
        assert_eq!(estimate_by_stage(&g, &[r1], &[("unused", vec![unused])], "rest"), [("unused", 0), ("rest", 3)]);
    }

    #[test]
    fn deep_expressions_are_bound_to_stay_shallow() {
        // A chain of products nested deeper than MAX_INLINE_DEPTH gets a binding part way.
        let mut g = Graph::new(vec![0.0]);
        let q = g.var(Var::Q(0));
        let mut e = q;
        for k in 0..(2 * MAX_INLINE_DEPTH) {
            e = g.in_mode(Mode::RECURSIVE, |g| {
                let c = g.constant(1.0 + k as f64);
                let sum = g.add(e, c);
                g.mul(sum, q)
            });
        }
        let plan = schedule(&g, &[e], Roots::Inline);
        assert!(!plan.bound.is_empty(), "a {}-deep expression is written in parts", 4 * MAX_INLINE_DEPTH);
    }
}
