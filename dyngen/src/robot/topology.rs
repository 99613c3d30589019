//! The kinematic tree as data: which joint each joint hangs from.
//!
//! Joints are numbered so that a parent comes before its children (`λ(k) < k`), as Featherstone
//! and Pinocchio number them; a serial chain is the tree with `λ(k) = k - 1`. Every stage walks
//! the tree through this value, never through index arithmetic, so chains are one special case.

/// The parent array `λ` and what follows from it, computed once per robot.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Topology {
    parent: Vec<Option<usize>>,
    children: Vec<Vec<usize>>,
    /// `subtree[k]`: k and its descendants, increasing.
    subtree: Vec<Vec<usize>>,
    /// `depth[k]`: the number of k's strict ancestors.
    depth: Vec<usize>,
}

impl Topology {
    /// The tree with the given parents. Panics unless every parent precedes its child: the
    /// readers number joints depth-first, so this is an internal invariant, not an input error.
    pub fn new(parent: Vec<Option<usize>>) -> Topology {
        let n = parent.len();
        let mut children = vec![Vec::new(); n];
        let mut depth = vec![0; n];
        for (k, p) in parent.iter().enumerate() {
            if let Some(p) = *p {
                assert!(p < k, "joint {k}'s parent {p} must come before it");
                children[p].push(k);
                depth[k] = depth[p] + 1;
            }
        }
        let mut subtree = vec![Vec::new(); n];
        for k in (0..n).rev() {
            let mut s = vec![k];
            for &c in &children[k] {
                s.extend_from_slice(&subtree[c]);
            }
            s.sort_unstable();
            subtree[k] = s;
        }
        Topology { parent, children, subtree, depth }
    }

    /// The serial chain of `n` joints.
    pub fn chain(n: usize) -> Topology {
        Topology::new((0..n).map(|k| k.checked_sub(1)).collect())
    }

    /// The number of joints.
    pub fn len(&self) -> usize {
        self.parent.len()
    }

    /// Whether there is no joint.
    pub fn is_empty(&self) -> bool {
        self.parent.is_empty()
    }

    /// `λ(k)`, or `None` for a joint on the base.
    pub fn parent(&self, k: usize) -> Option<usize> {
        self.parent[k]
    }

    /// The parent array, `None` for joints on the base.
    pub fn parents(&self) -> &[Option<usize>] {
        &self.parent
    }

    /// The joints hanging directly from k, increasing.
    pub fn children(&self, k: usize) -> &[usize] {
        &self.children[k]
    }

    /// k and every joint below it, increasing.
    pub fn subtree(&self, k: usize) -> &[usize] {
        &self.subtree[k]
    }

    /// k's strict ancestors, nearest first.
    pub fn ancestors(&self, k: usize) -> Ancestors<'_> {
        Ancestors { topology: self, next: self.parent[k] }
    }

    /// The joints from the base to k, k included, increasing (Pinocchio's `supports`).
    pub fn support(&self, k: usize) -> Vec<usize> {
        let mut s: Vec<usize> = self.ancestors(k).collect();
        s.reverse();
        s.push(k);
        s
    }

    /// The number of k's strict ancestors.
    pub fn depth(&self, k: usize) -> usize {
        self.depth[k]
    }

    /// Whether `a` is `k` or one of its ancestors.
    pub fn is_ancestor(&self, a: usize, k: usize) -> bool {
        a <= k && self.subtree[a].binary_search(&k).is_ok()
    }

    /// Whether `a` and `b` lie on one path from the base (one is the other's ancestor): the
    /// entry `d_ab` of D is an exact zero otherwise.
    pub fn related(&self, a: usize, b: usize) -> bool {
        self.is_ancestor(a.min(b), a.max(b))
    }

    /// Whether `d_ab` can depend on `q_c`: `c` lies strictly below the shallower of the two,
    /// on the path to the deeper one or below it. On a chain that is `c > min(a, b)`, the
    /// lectures' dependency rule.
    pub fn moves(&self, a: usize, b: usize, c: usize) -> bool {
        let (a, b) = (a.min(b), a.max(b));
        c != a && self.related(a, b) && self.is_ancestor(a, c) && self.related(b, c)
    }

    /// Whether every joint's parent is the joint before it.
    pub fn is_chain(&self) -> bool {
        self.parent.iter().enumerate().all(|(k, p)| *p == k.checked_sub(1))
    }

    /// The joints with no joint below them, increasing.
    pub fn leaves(&self) -> Vec<usize> {
        (0..self.len()).filter(|&k| self.children[k].is_empty()).collect()
    }

    /// Joints paired across sibling subtrees of one shape: a humanoid's left leg with its right
    /// one, a quadruped's front legs, then its hind legs. Subtrees hanging from one parent (or
    /// from the base) whose joints have one shape, by `same` and child by child in order, are
    /// taken two at a time in the order of their first joints, and their joints are paired in
    /// that order; subtrees below a pair are not searched again. `(left, right)`, each joint
    /// in at most one pair, the left one first of the two.
    pub fn mirrored(&self, same: impl Fn(usize, usize) -> bool) -> Vec<(usize, usize)> {
        let alike = |a: usize, b: usize| -> bool {
            let (sa, sb) = (&self.subtree[a], &self.subtree[b]);
            sa.len() == sb.len()
                && sa.iter().zip(sb).all(|(&x, &y)| {
                    same(x, y)
                        && self.children[x].len() == self.children[y].len()
                        && self.parent[x].map(|p| sa.binary_search(&p).ok())
                            == self.parent[y].map(|p| sb.binary_search(&p).ok())
                })
        };
        let mut pairs = Vec::new();
        let mut stack: Vec<Vec<usize>> = vec![(0..self.len()).filter(|&k| self.parent[k].is_none()).collect()];
        while let Some(siblings) = stack.pop() {
            let mut taken = vec![false; siblings.len()];
            for i in 0..siblings.len() {
                if taken[i] {
                    continue;
                }
                let partner = (i + 1..siblings.len()).find(|&j| !taken[j] && alike(siblings[i], siblings[j]));
                match partner {
                    Some(j) => {
                        taken[j] = true;
                        let (a, b) = (siblings[i], siblings[j]);
                        pairs.extend(self.subtree[a].iter().copied().zip(self.subtree[b].iter().copied()));
                    }
                    None => stack.push(self.children[siblings[i]].to_vec()),
                }
            }
        }
        pairs.sort_unstable();
        pairs
    }
}

/// The iterator of [`Topology::ancestors`].
#[derive(Clone, Debug)]
pub struct Ancestors<'t> {
    topology: &'t Topology,
    next: Option<usize>,
}

impl Iterator for Ancestors<'_> {
    type Item = usize;
    fn next(&mut self) -> Option<usize> {
        let k = self.next?;
        self.next = self.topology.parent[k];
        Some(k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 0 - 1 - 2 and 0 - 3 - 4, 3 - 5: a branch off a branch.
    fn tree() -> Topology {
        Topology::new(vec![None, Some(0), Some(1), Some(0), Some(3), Some(3)])
    }

    #[test]
    fn chain_is_the_tree_of_predecessors() {
        let t = Topology::chain(4);
        assert!(t.is_chain());
        assert_eq!(t.subtree(1), &[1, 2, 3]);
        assert_eq!(t.ancestors(3).collect::<Vec<_>>(), vec![2, 1, 0]);
        assert_eq!(t.leaves(), vec![3]);
        for a in 0..4 {
            for b in 0..4 {
                for c in 0..4 {
                    assert_eq!(t.moves(a, b, c), c > a.min(b), "{a} {b} {c}");
                }
            }
        }
    }

    #[test]
    fn tree_relations() {
        let t = tree();
        assert!(!t.is_chain());
        assert_eq!(t.children(0), &[1, 3]);
        assert_eq!(t.subtree(0), &[0, 1, 2, 3, 4, 5]);
        assert_eq!(t.subtree(3), &[3, 4, 5]);
        assert_eq!(t.support(5), vec![0, 3, 5]);
        assert_eq!(t.depth(4), 2);
        assert_eq!(t.leaves(), vec![2, 4, 5]);
        assert!(t.is_ancestor(0, 4) && t.is_ancestor(3, 3) && !t.is_ancestor(1, 4) && !t.is_ancestor(4, 3));
        assert!(t.related(4, 0) && !t.related(2, 4) && !t.related(4, 5));
        // d_04 depends on q_3 (on the path) and on nothing below 4, nor on the other branch.
        assert!(t.moves(0, 4, 3) && t.moves(0, 4, 4) && !t.moves(0, 4, 1) && !t.moves(0, 4, 5));
        // d_33 depends on what hangs below 3.
        assert!(t.moves(3, 3, 4) && t.moves(3, 3, 5) && !t.moves(3, 3, 3) && !t.moves(3, 3, 0));
        // Unrelated joints: an exact zero.
        assert!((0..6).all(|c| !t.moves(2, 4, c)));
    }

    #[test]
    fn mirrored_subtrees_pair_joint_by_joint() {
        // A humanoid: two legs of 2 on the base, a torso with two arms of 3 (a branch at the
        // second joint) and a head of 1. Joints: 0-1 leg, 2-3 leg, 4 torso, 5-7 arm with 7 off
        // 5, 8-10 arm likewise, 11 head.
        let p = vec![None, Some(0), None, Some(2), None, Some(4), Some(5), Some(5), Some(4), Some(8), Some(8), Some(4)];
        let t = Topology::new(p);
        assert_eq!(t.mirrored(|_, _| true), vec![(0, 2), (1, 3), (5, 8), (6, 9), (7, 10)]);
        // A prismatic joint on one side only: the legs no longer pair.
        assert_eq!(t.mirrored(|a, b| (a == 1) == (b == 1)), vec![(5, 8), (6, 9), (7, 10)]);
        // Subtrees of one size, but the branch at another joint: they do not pair; the two
        // branches of the first do, with each other.
        let q = Topology::new(vec![None, Some(0), Some(0), None, Some(3), Some(4)]);
        assert_eq!(q.mirrored(|_, _| true), vec![(1, 2)]);
        // A quadruped's four legs: the first two, then the last two.
        let legs = Topology::new(vec![None, Some(0), None, Some(2), None, Some(4), None, Some(6)]);
        assert_eq!(legs.mirrored(|_, _| true), vec![(0, 2), (1, 3), (4, 6), (5, 7)]);
        assert!(Topology::chain(4).mirrored(|_, _| true).is_empty());
    }

    #[test]
    #[should_panic(expected = "must come before")]
    fn parents_come_first() {
        Topology::new(vec![Some(1), None]);
    }
}
