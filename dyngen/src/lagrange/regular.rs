//! Checks of a built model: D must be regular, and its constants finite.

use super::Model;
use super::types::MassEntry;
use crate::error::{Diagnostic, Error, Severity};
use crate::sym::{Env, Evaluator, Id, Node, poly};

impl Model {
    /// Checks that D(q) is positive definite at sampled states: a joint that moves neither
    /// mass nor rotor inertia makes it singular, and `forward_dynamics` would divide by zero.
    /// That is an error, or under relaxed physical consistency
    /// ([`crate::Robot::strict_consistency`]) a warning, returned: the model is then right for
    /// everything but what divides by D's pivots (the forward dynamics, `D^-1`, the forward
    /// derivatives and the integrators), which give infinities or NaN.
    pub fn check_regular(&mut self) -> Result<Vec<Diagnostic>, Error> {
        let n = self.dof;
        // The recursion's D: the same values as the trace form, and cheap to build for any chain.
        let mass = self.mass_matrix_crba();
        let flat: Vec<Id> = mass.iter().flatten().copied().collect();
        let mut outputs = flat.clone();
        outputs.extend(self.inverse_dynamics());
        outputs.push(self.potential_energy());
        // A moving root's coordinates come first: its pose does not enter M.
        let first = self.root_nv();
        let overflow = self.graph.reachable(&outputs).into_iter().any(|id| match self.graph.node(id) {
            Node::Const(c) => !c.get().is_finite(),
            Node::Add(ts, k) => !k.get().is_finite() || ts.iter().any(|(_, c)| !c.get().is_finite()),
            Node::Mul(_, k) => !k.get().is_finite(),
            _ => false,
        });
        if overflow {
            let msg = "the model's constants overflow f64: masses, lengths or inertias are too large to compute with";
            return Err(Diagnostic::file(&self.description.source, msg).into());
        }
        let ev = Evaluator::new(&self.graph, &flat);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = |lo: f64, hi: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        let (mut warnings, mut singular_joints) = (Vec::new(), Vec::new());
        for _ in 0..8 {
            let q: Vec<f64> = std::iter::repeat_n(0.0, first)
                .chain(self.description.limits.iter().map(|l| match *l {
                    Some([lo, hi]) => uniform(lo, hi),
                    None => uniform(-std::f64::consts::PI, std::f64::consts::PI),
                }))
                .collect();
            let d = ev.eval(&self.graph, &Env::positions(&q));
            let scale = (0..n).map(|i| d[i * n + i].abs()).fold(0.0, f64::max);
            // LDL^T pivots; one that vanishes names a joint that adds no inertia. Relaxed, the
            // factorisation goes on past it (as if the joint were decoupled) to find the others.
            let mut l = vec![0.0; n * n];
            let mut pivots = vec![0.0; n];
            for j in 0..n {
                let mut p = d[j * n + j];
                for k in 0..j {
                    p -= l[j * n + k] * l[j * n + k] * pivots[k];
                }
                pivots[j] = p;
                if p.is_nan() || p <= 1e-12 * scale.max(f64::MIN_POSITIVE) {
                    let desc = &self.description;
                    if j < first {
                        let message = format!(
                            "the floating base moves no mass or inertia along its coordinate {j} (v_x, v_y, v_z, w_x, w_y, w_z): M(q) is singular; the robot needs mass, and an inertia that is not flat"
                        );
                        return Err(Diagnostic::file(&desc.source, message).into());
                    }
                    let joint = j - first;
                    let singular = format!(
                        "joint `{}` moves no mass or rotor inertia that the joints before it do not already move: D(q) is singular (pivot {p:e} at q = {q:?})",
                        desc.joint_names[joint]
                    );
                    let found = |severity, message| Diagnostic {
                        severity,
                        file: desc.source.clone(),
                        location: desc.joint_locations[joint],
                        message,
                        option: None,
                        item: None,
                    };
                    if desc.strict_consistency {
                        let message = format!(
                            "{singular}, so the forward dynamics is undefined; give its link mass or inertia, or a rotor inertia (or, to model it anyway, relax the physical-consistency checks: physical_consistency = \"warn\")"
                        );
                        return Err(found(Severity::Error, message).into());
                    }
                    if !singular_joints.contains(&j) {
                        singular_joints.push(j);
                        let message = format!(
                            "{singular}: forward_dynamics, mass_matrix_inverse, the forward derivatives and the integrators divide by zero there (infinities or NaN); everything else is exact"
                        );
                        warnings.push(found(Severity::Warning, message));
                    }
                    pivots[j] = scale.max(1.0);
                    continue;
                }
                for i in j + 1..n {
                    let mut v = d[i * n + j];
                    for k in 0..j {
                        v -= l[i * n + k] * l[j * n + k] * pivots[k];
                    }
                    l[i * n + j] = v / p;
                }
            }
        }
        warnings.sort_by_key(|w| w.location);
        Ok(warnings)
    }

    /// D's pattern, entry by entry over the velocities (on a floating base the base's six
    /// first): [`MassEntry::Branches`] where the coordinates are on different branches (an exact
    /// zero of the topology), else whether the entry is a constant (zero or not) or varies with
    /// q, read off [`Model::mass_matrix_dependencies`] with the same `cap`.
    pub fn mass_matrix_pattern(&mut self, cap: usize) -> Vec<Vec<MassEntry>> {
        let deps = self.mass_matrix_dependencies(cap);
        let d = if self.is_floating() { self.mass_matrix_crba() } else { self.mass_matrix() };
        let topology = self.coordinate_topology();
        let n = self.dof;
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| match self.graph.as_const(d[i][j]) {
                        _ if !topology.related(i, j) => MassEntry::Branches,
                        Some(0.0) => MassEntry::Zero,
                        _ if deps[i][j] == 0 => MassEntry::Constant,
                        _ => MassEntry::Varies(deps[i][j]),
                    })
                    .collect()
            })
            .collect()
    }

    /// For every d_ij, the joints it depends on (bit k for joint k). Exact where the entry's
    /// reduced polynomial form fits in `cap` terms; the graph's structural set otherwise.
    /// On a floating base D is `NV x NV`, the base's six velocities first, and in the base
    /// frame, so that no entry depends on the base's pose: the sets hold joints only.
    pub fn mass_matrix_dependencies(&mut self, cap: usize) -> Vec<Vec<crate::sym::Mask>> {
        // The trace D is a fixed base's; a moving root's D is the recursion's.
        let (d, shift) =
            if self.is_floating() { (self.mass_matrix_crba(), self.root_nv()) } else { (self.mass_matrix(), 0) };
        let flat: Vec<Id> = d.iter().flatten().copied().collect();
        let polys = poly::expand(&self.graph, &flat, cap);
        let n = self.dof;
        let of = |i: usize, j: usize| polys[i * n + j].as_ref().map_or(self.graph.deps(d[i][j]), |p| p.deps());
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let mask = of(i, j);
                        debug_assert_eq!(mask & ((1 << shift) - 1), 0, "D is independent of the base's pose");
                        mask >> shift
                    })
                    .collect()
            })
            .collect()
    }
}
