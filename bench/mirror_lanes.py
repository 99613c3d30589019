#!/usr/bin/env python3
"""A measurement, not product code: what two-lane SIMD over mirrored limbs would give.

A humanoid's left and right legs (and arms) compute the same expressions with the other side's
sines, velocities and constants. This script pairs such statements of one emitted function into
two-lane statements (x86-64 SSE2 and FMA intrinsics) by rewriting the module's text, checks that
the rewritten function gives the same numbers bit for bit, and times both in one program, in
turn. It is the experiment of the session note of 2026-12-23 (#20); as a feature, the emitter
would pair on the expression graph itself, with portable fallbacks.

    cargo build --release -p dyngen
    target/release/dyngen emit target/pinocchio-bench/talos_reduced.urdf --floating-base \\
        --no-identification --no-derivatives -o /tmp/talos.rs
    bench/mirror_lanes.py /tmp/talos.rs --function inverse_dynamics

Lanes: joint `..left..` with the joint whose name has `right` for `left` (JOINT_NAMES; `--sides`
names other pairs, `FL_=FR_,HL_=HR_` for a quadruped's front and hind legs). A
statement pairs with another when both read the same operands up to the lanes (the other lane's
joint inputs and sines, statements paired already) and differ at most in constants; statements
of neither lane pair when they differ in constants only (a limb's attachment to the base). What
the two lanes write differently stays scalar: a sum whose terms the simplifier signed or ordered
otherwise, a mirrored joint axis (the grippers'), and whatever mixes the lanes (the base, the
torso). The function must be one of straight-line `let tN = ..;` and `out[k] = tN;` statements
after its `sin_cos` call, as the emitter writes f64 functions with results stored in place.
"""
import argparse
import heapq
import os
import re
import subprocess

TOKEN = re.compile(
    r"\s*(qdd\[\d+\]|qd\[\d+\]|tau\[\d+\]|gravity_base\[\d+\]|[A-Za-z_][A-Za-z_0-9]*|\d+\.\d*(?:e-?\d+)?|\d+|[-+*/(),])"
)


def tokens(expr):
    """The expression's tokens, a unary minus before a constant part of it (lanes may differ in
    a constant's sign)."""
    out, i = [], 0
    while i < len(expr):
        m = TOKEN.match(expr, i)
        assert m, f"cannot read {expr[i:]!r}"
        x, i = m.group(1), m.end()
        if out and out[-1] == "-" and (len(out) == 1 or out[-2] in "(,+-*/") and is_const(x):
            out[-1] = "-" + x
        else:
            out.append(x)
    return out


def is_temp(x):
    return re.fullmatch(r"t\d+", x) is not None


def is_const(x):
    return re.fullmatch(r"-?(K\d+|\d.*)", x) is not None


def is_atom(x):
    return re.fullmatch(r"qdd?\[\d+\]|tau\[\d+\]|[sc]\d+|gravity_base\[\d+\]", x) is not None


def rewrite(fn, lanes):
    """`fn` with its mirrored statements paired: (its text, statements paired, statements)."""
    prelude_end = fn.index("]);", fn.index("sin_cos([")) + 3
    prelude, body = fn[:prelude_end], fn[prelude_end:]
    stmts = []
    for m in re.finditer(r"let (t\d+) = (.*?);|out\[(\d+)\] = (t\d+);", body, re.S):
        if m.group(1):
            # One line, without the trailing commas of rustfmt's wrapped calls.
            stmts.append(("let", m.group(1), re.sub(r",\s*\)", ")", " ".join(m.group(2).split()))))
        else:
            stmts.append(("out", int(m.group(3)), m.group(4)))
    defs = {s[1]: s[2] for s in stmts if s[0] == "let"}
    pos = {s[1]: i for i, s in enumerate(stmts) if s[0] == "let"}
    order = [s[1] for s in stmts if s[0] == "let"]
    toks = {t: tokens(e) for t, e in defs.items()}

    # The right lane's inputs, each named by its left one: velocities, accelerations, torques
    # and the sines and cosines (`s7` is coordinate 6's).
    right_atoms = {}
    for i, j in lanes.items():
        for pre in ("qd", "qdd", "tau"):
            right_atoms[f"{pre}[{j}]"] = f"{pre}[{i}]"
        for pre in ("s", "c"):
            right_atoms[f"{pre}{j + 1}"] = f"{pre}{i + 1}"
    left_atoms = set(right_atoms.values())
    pair, partner = {}, {}  # left -> right, right -> left

    def lanes_of(seed_l, seed_r):
        """The statements that read the left lane, and those that read the right one."""
        left, right = set(seed_l), set(seed_r)
        for t in order:
            if any(x in left_atoms or x in left for x in toks[t]):
                left.add(t)
            if any(x in right_atoms or x in right for x in toks[t]):
                right.add(t)
        return left, right

    def match(t, ts):
        """Pairs `t` with the first pending statement of the same signature, or leaves it pending."""
        other = pending.pop(("R" if ts[0] == "L" else "L", ts[1]), None)
        if other is None:
            pending.setdefault(ts, t)
            return
        a, b = (t, other) if ts[0] == "L" else (other, t)
        pair[a], partner[b] = b, a

    def abstract(t):
        return tuple("C" if is_const(x) else x for x in toks[t])

    left, right = lanes_of((), ())
    pending = {}
    for t in order:
        if t not in left and t not in right and any(is_const(x) for x in toks[t]):
            # Of neither lane, differing in constants only: the first is the left one.
            sig = abstract(t)
            other = pending.pop(sig, None)
            if other is None:
                pending[sig] = t
            else:
                pair[other], partner[t] = t, other
    left, right = lanes_of(pair.keys(), partner.keys())
    while True:
        before = len(pair)
        pending = {}
        for t in order:
            if (t in left) == (t in right) or t in pair or t in partner:
                continue
            if t in left:
                match(t, ("L", abstract(t)))
            else:
                sig = tuple("C" if is_const(x) else right_atoms.get(x, partner.get(x, x)) for x in toks[t])
                match(t, ("R", sig))
        if len(pair) == before:
            break

    # Units (a pair, or one statement) in a topological order, by their original places; each
    # result stored right after the unit that computes it.
    unit_of, units = {}, []
    for t in order:
        if t in partner:
            continue
        members = [t, pair[t]] if t in pair else [t]
        for m in members:
            unit_of[m] = len(units)
        units.append(members)
    deps = [{unit_of[x] for m in ms for x in toks[m] if x in unit_of and unit_of[x] != unit_of[m]} for ms in units]
    users = [[] for _ in units]
    for u, d in enumerate(deps):
        for x in d:
            users[x].append(u)
    indegree = [len(d) for d in deps]
    heap = [(max(pos[m] for m in units[u]), u) for u in range(len(units)) if indegree[u] == 0]
    heapq.heapify(heap)
    stores = {}
    for s in stmts:
        if s[0] == "out":
            stores.setdefault(s[2], []).append(s[1])
    lines, done = [], 0
    while heap:
        _, u = heapq.heappop(heap)
        done += 1
        members = units[u]
        if len(members) == 1:
            lines.append(f"    let {members[0]} = {defs[members[0]]};")
        else:
            a, b = members
            out = []
            for x, y in zip(toks[a], toks[b]):
                if x in pair:
                    out.append("p" + x[1:])
                elif is_temp(x):
                    out.append(f"F2::splat({x})")
                elif is_const(x) or is_atom(x):
                    out.append(f"F2::splat({x})" if x == y else f"f2({x}, {y})")
                elif x in ("fma", "coulomb"):
                    out.append(x + "2")
                else:
                    out.append(x)
            lines.append(f"    let p{a[1:]} = {' '.join(out)};")
            lines.append(f"    let {a} = p{a[1:]}.lane0();")
            lines.append(f"    let {b} = p{a[1:]}.lane1();")
        for m in members:
            lines.extend(f"    out[{k}] = {m};" for k in stores.get(m, []))
        for v in users[u]:
            indegree[v] -= 1
            if indegree[v] == 0:
                heapq.heappush(heap, (max(pos[m] for m in units[v]), v))
    assert done == len(units), "the pairs made a cycle"
    return prelude + "\n" + "\n".join(lines) + "\n    out\n}\n", 2 * len(pair), len(defs)


KERNEL = """
use core::arch::x86_64::*;
/// Two lanes: the left limb's value, then the right one's.
#[derive(Clone, Copy)]
struct F2(__m128d);
impl F2 {
    #[inline(always)]
    fn splat(x: f64) -> F2 { unsafe { F2(_mm_set1_pd(x)) } }
    #[inline(always)]
    fn lane0(self) -> f64 { unsafe { _mm_cvtsd_f64(self.0) } }
    #[inline(always)]
    fn lane1(self) -> f64 { unsafe { _mm_cvtsd_f64(_mm_unpackhi_pd(self.0, self.0)) } }
}
#[inline(always)]
fn f2(a: f64, b: f64) -> F2 { unsafe { F2(_mm_set_pd(b, a)) } }
impl core::ops::Add for F2 { type Output = F2; #[inline(always)] fn add(self, o: F2) -> F2 { unsafe { F2(_mm_add_pd(self.0, o.0)) } } }
impl core::ops::Sub for F2 { type Output = F2; #[inline(always)] fn sub(self, o: F2) -> F2 { unsafe { F2(_mm_sub_pd(self.0, o.0)) } } }
impl core::ops::Mul for F2 { type Output = F2; #[inline(always)] fn mul(self, o: F2) -> F2 { unsafe { F2(_mm_mul_pd(self.0, o.0)) } } }
impl core::ops::Div for F2 { type Output = F2; #[inline(always)] fn div(self, o: F2) -> F2 { unsafe { F2(_mm_div_pd(self.0, o.0)) } } }
impl core::ops::Neg for F2 { type Output = F2; #[inline(always)] fn neg(self) -> F2 { unsafe { F2(_mm_xor_pd(self.0, _mm_set1_pd(-0.0))) } } }
#[inline(always)]
fn fma2(a: F2, b: F2, c: F2) -> F2 { unsafe { F2(_mm_fmadd_pd(a.0, b.0, c.0)) } }
#[inline(always)]
fn coulomb2(x: F2, p: F2, m: F2) -> F2 { f2(coulomb(x.lane0(), p.lane0(), m.lane0()), coulomb(x.lane1(), p.lane1(), m.lane1())) }
"""

HARNESS = r"""
#![allow(unused_variables)]
use std::hint::black_box;
use std::time::Instant;
#[allow(dead_code, unused, clippy::all)]
mod scalar { include!("scalar.rs"); }
#[allow(dead_code, unused, clippy::all)]
mod lanes { include!("lanes.rs"); }

fn states<const N: usize>(n: usize, seed: u64, floating: bool) -> Vec<[f64; N]> {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15 ^ seed;
    (0..n).map(|_| {
        let mut q = [0.0; N];
        for v in q.iter_mut() { x ^= x << 13; x ^= x >> 7; x ^= x << 17; *v = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0; }
        if floating && N >= 7 { let s = q[3..7].iter().map(|v| v * v).sum::<f64>().sqrt(); q[3..7].iter_mut().for_each(|v| *v /= s); }
        q
    }).collect()
}

/// The lowest time per call over 15 runs of about a millisecond each.
fn lowest(mut call: impl FnMut(usize)) -> f64 {
    let start = Instant::now();
    let mut calls = 0;
    while start.elapsed().as_micros() < 1000 { call(calls); calls += 1; }
    let mut best = f64::MAX;
    for _ in 0..15 {
        let t = Instant::now();
        for i in 0..calls { call(i); }
        best = best.min(t.elapsed().as_nanos() as f64 / calls as f64);
    }
    best
}

fn main() {
    let q = states::<{ scalar::NQ_ }>(64, 1, FLOATING);
    let v = states::<{ scalar::NV_ }>(64, 2, false);
    let a = states::<{ scalar::NV_ }>(64, 3, false);
    for i in 0..64 {
        let (x, y) = (scalar::FUNCTION(CALL), lanes::FUNCTION(CALL));
        assert!(x.iter().zip(&y).all(|(x, y)| x.to_bits() == y.to_bits()), "state {i}: the lanes differ");
    }
    println!("the two-lane function equals the scalar one bit for bit on 64 states");
    for _ in 0..ROUNDS {
        let s = lowest(|i| { black_box(scalar::FUNCTION(CALL)); });
        let l = lowest(|i| { black_box(lanes::FUNCTION(CALL)); });
        println!("scalar {s:.1} ns, two lanes {l:.1} ns ({:+.1}%)", 100.0 * (l / s - 1.0));
    }
}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("module", help="a module `dyngen emit` wrote (f64, the default scalar)")
    ap.add_argument("--function", default="inverse_dynamics")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument(
        "--sides",
        default="left=right",
        help="how the two sides' joint names differ, `A=B` pairs joint ..A.. with ..B.. "
        "(several, comma-separated: `FL_=FR_,HL_=HR_` for a quadruped's legs)",
    )
    args = ap.parse_args()
    src = open(args.module).read()
    listed = re.search(r"pub const JOINT_NAMES: \[&str; NJ\] = \[(.*?)\];", src, re.S).group(1)
    names = re.findall(r'"([^"]*)"', listed)
    floating = "pub const NQ" in src
    first = 6 if floating else 0
    lanes = {}
    for side in args.sides.split(","):
        one, other = side.split("=")
        for k, n in enumerate(names):
            if one in n and n.replace(one, other) in names:
                lanes[first + k] = first + names.index(n.replace(one, other))
    start = src.index(f"pub fn {args.function}(")
    end = src.index("\n}\n", start) + 3
    text, paired, total = rewrite(src[start:end], lanes)
    print(f"{args.function}: {paired} of {total} statements in two-lane pairs ({len(lanes)} pairs of joints)")
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    scratch = os.path.join(root, "target", "mirror-lanes")
    os.makedirs(os.path.join(scratch, "src"), exist_ok=True)
    with open(os.path.join(scratch, "src", "scalar.rs"), "w") as f:
        f.write(src)
    with open(os.path.join(scratch, "src", "lanes.rs"), "w") as f:
        f.write(src[:start] + text + src[end:] + KERNEL)
    with open(os.path.join(scratch, "Cargo.toml"), "w") as f:
        f.write('[package]\nname = "mirror-lanes"\nversion = "0.0.0"\nedition = "2021"\n\n'
                "[profile.release]\ndebug = false\n\n[workspace]\n")
    arity = src[start:src.index("{", start)].count(": &[")
    call = ", ".join(f"black_box(&{x}[i % 64])" for x in ["q", "v", "a"][:arity])
    nq, nv = ("NQ", "NV") if floating else ("DOF", "DOF")
    harness = HARNESS.replace("NQ_", nq).replace("NV_", nv).replace("FLOATING", str(floating).lower())
    harness = harness.replace("FUNCTION", args.function).replace("CALL", call).replace("ROUNDS", str(args.rounds))
    with open(os.path.join(scratch, "src", "main.rs"), "w") as f:
        f.write(harness)
    env = dict(os.environ, RUSTFLAGS="-C target-cpu=native")
    env.pop("CARGO_TARGET_DIR", None)
    subprocess.run(["cargo", "build", "--release", "-q"], cwd=scratch, env=env, check=True)
    subprocess.run([os.path.join(scratch, "target", "release", "mirror-lanes")], check=True)


if __name__ == "__main__":
    main()
