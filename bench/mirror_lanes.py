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
names other pairs, `FL_=FR_,HL_=HR_` for a quadruped's front and hind legs). Two statements pair
when their expression trees have one shape up to signs (negations, `+` against `-`) and read the
same operands up to the lanes (the other lane's joint inputs and sines, statements paired
already), constants free; a sign that differs is taken into a constant's lane, or is a flip of
one lane (a xor). Statements of neither lane pair when they differ in constants only (a limb's
attachment to the base). What stays scalar: sums whose terms the simplifier ordered otherwise,
and whatever mixes the lanes (the base, the torso). The function must be one of straight-line `let tN = ..;` and `out[k] = tN;` statements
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
    """The expression's tokens."""
    out, i = [], 0
    while i < len(expr):
        m = TOKEN.match(expr, i)
        assert m, f"cannot read {expr[i:]!r}"
        out.append(m.group(1))
        i = m.end()
    return out


def parse(toks):
    """The tree of an expression's tokens: ("leaf", x), ("neg", e), ("bin", op, l, r) or
    ("call", f, [args]); unary minus binds tighter than `*`, as in Rust."""
    at = 0

    def take():
        nonlocal at
        at += 1
        return toks[at - 1]

    def primary():
        t = take()
        if t == "-":
            return ("neg", primary())
        if t == "(":
            e = binary(0)
            assert take() == ")"
            return e
        if at < len(toks) and toks[at] == "(" and re.fullmatch(r"[a-z_]\w*", t):
            take()
            args = [binary(0)]
            while take() == ",":
                args.append(binary(0))
            return ("call", t, args)
        return ("leaf", t)

    precedence = {"+": 1, "-": 1, "*": 2, "/": 2}

    def binary(least):
        left = primary()
        while at < len(toks) and precedence.get(toks[at], 0) > least:
            op = take()
            left = ("bin", op, left, binary(precedence[op]))
        return left

    e = binary(0)
    assert at == len(toks), toks[at:]
    return e


def is_temp(x):
    return re.fullmatch(r"t\d+", x) is not None


def is_const(x):
    return re.fullmatch(r"K\d+|\d.*", x) is not None


def shape(e, name):
    """The tree without signs: negations dropped, `-` as `+`, constants as C, names through `name`."""
    if e[0] == "leaf":
        return "C" if is_const(e[1]) else name(e[1])
    if e[0] == "neg":
        return shape(e[1], name)
    if e[0] == "bin":
        return ("+" if e[1] in "+-" else e[1], shape(e[2], name), shape(e[3], name))
    return (e[1],) + tuple(shape(a, name) for a in e[2])


def leaves(e, out):
    """The names and numbers of a tree, appended to `out`."""
    if e[0] == "leaf":
        out.append(e[1])
    elif e[0] == "neg":
        leaves(e[1], out)
    else:
        for child in (e[2:] if e[0] == "bin" else e[2]):
            leaves(child, out)
    return out


class Unpairable(Exception):
    pass


def flip(code, s):
    """`code` with the lanes where s is -1 negated."""
    if s == (1, 1):
        return code
    if s == (-1, -1):
        return f"(-{code})"
    return f"flip({code}, {str(s[0] < 0).lower()}, {str(s[1] < 0).lower()})"


def const_leaf(e):
    """A constant leaf, or the negation of one: its literal with the sign, else None."""
    if e[0] == "leaf" and is_const(e[1]):
        return e[1]
    if e[0] == "neg" and e[1][0] == "leaf" and is_const(e[1][1]):
        return "-" + e[1][1]
    return None


def emit(a, b, pair):
    """Two-lane code for the left lane's tree `a` and the right one's `b`, of one shape: (code,
    signs), lane i of the code being signs[i] times lane i's value. Raises Unpairable where the
    two differ otherwise than in signs, constants and lanes."""
    x, y = const_leaf(a), const_leaf(b)
    if x is not None and y is not None:
        # A constant takes its sign into its lane.
        return (f"F2::splat({x})" if x == y else f"f2({x}, {y})"), (1, 1)
    if a[0] == "neg" or b[0] == "neg":
        ia, sa = (a[1], -1) if a[0] == "neg" else (a, 1)
        ib, sb = (b[1], -1) if b[0] == "neg" else (b, 1)
        code, (u, v) = emit(ia, ib, pair)
        return code, (u * sa, v * sb)
    if a[0] == "leaf":
        x, y = a[1], b[1]
        if x in pair:
            return "p" + x[1:], (1, 1)
        if is_temp(x):
            if x != y:
                raise Unpairable
            return f"F2::splat({x})", (1, 1)
        return (f"F2::splat({x})" if x == y else f"f2({x}, {y})"), (1, 1)
    if a[0] == "bin":
        lc, ls = emit(a[2], b[2], pair)
        rc, rs = emit(a[3], b[3], pair)
        if a[1] in "*/":
            if a[1] != b[1]:
                raise Unpairable
            return f"({lc} {a[1]} {rc})", (ls[0] * rs[0], ls[1] * rs[1])
        # Lane i is ls_i L + o_i rs_i R = ls_i (L + t_i R).
        o = (1 if a[1] == "+" else -1, 1 if b[1] == "+" else -1)
        t = (o[0] * rs[0] * ls[0], o[1] * rs[1] * ls[1])
        if t == (1, 1):
            return f"({lc} + {rc})", ls
        if t == (-1, -1):
            return f"({lc} - {rc})", ls
        return f"({lc} + {flip(rc, t)})", ls
    if a[1] != b[1] or len(a[2]) != len(b[2]):
        raise Unpairable
    args = [emit(u, v, pair) for u, v in zip(a[2], b[2])]
    if a[1] == "fma":
        (ac, sa), (bc, sb), (cc, sc) = args
        p = (sa[0] * sb[0], sa[1] * sb[1])
        return f"fma2({ac}, {bc}, {flip(cc, (sc[0] * p[0], sc[1] * p[1]))})", p
    if any(s != (1, 1) for _, s in args):
        raise Unpairable
    return f"{a[1]}2({', '.join(c for c, _ in args)})", (1, 1)


def rewrite(fn, lanes):
    """`fn` with its mirrored statements paired: (its text, statements paired, statements)."""
    prelude_end = fn.index("]);", fn.index("sin_cos([")) + 3
    prelude, body = fn[:prelude_end], fn[prelude_end:]
    stmts = []
    for m in re.finditer(r"let (t\d+) = (.*?);|out\[(\d+)\] = (t\d+);", body, re.S):
        if m.group(1):
            stmts.append(("let", m.group(1), re.sub(r",\s*\)", ")", " ".join(m.group(2).split()))))
        else:
            stmts.append(("out", int(m.group(3)), m.group(4)))
    defs = {s[1]: s[2] for s in stmts if s[0] == "let"}
    pos = {s[1]: i for i, s in enumerate(stmts) if s[0] == "let"}
    order = [s[1] for s in stmts if s[0] == "let"]
    trees = {t: parse(tokens(e)) for t, e in defs.items()}
    names = {t: leaves(trees[t], []) for t in order}
    right_atoms = {}
    for i, j in lanes.items():
        for pre in ("qd", "qdd", "tau"):
            right_atoms[f"{pre}[{j}]"] = f"{pre}[{i}]"
        for pre in ("s", "c"):
            right_atoms[f"{pre}{j + 1}"] = f"{pre}{i + 1}"
    left_atoms = set(right_atoms.values())
    pair, partner, code = {}, {}, {}

    def lanes_of(seed_l, seed_r):
        left, right = set(seed_l), set(seed_r)
        for t in order:
            if any(x in left_atoms or x in left for x in names[t]):
                left.add(t)
            if any(x in right_atoms or x in right for x in names[t]):
                right.add(t)
        return left, right

    def accept(a, b):
        try:
            c, s = emit(trees[a], trees[b], pair)
        except Unpairable:
            return False
        pair[a], partner[b], code[a] = b, a, flip(c, s)
        return True

    left, right = lanes_of((), ())
    pending = {}
    for t in order:
        if t not in left and t not in right and any(is_const(x) for x in names[t]):
            sig = shape(trees[t], lambda x: x)
            other = pending.pop(sig, None)
            if other is None or not accept(other, t):
                pending[sig] = t
    left, right = lanes_of(pair.keys(), partner.keys())
    while True:
        before = len(pair)
        pending = {}
        for t in order:
            if (t in left) == (t in right) or t in pair or t in partner:
                continue
            if t in left:
                key, want = ("L", shape(trees[t], lambda x: x)), "R"
            else:
                key = ("R", shape(trees[t], lambda x: right_atoms.get(x, partner.get(x, x))))
                want = "L"
            other = pending.pop((want, key[1]), None)
            if other is None:
                pending.setdefault(key, t)
                continue
            a, b = (t, other) if key[0] == "L" else (other, t)
            if not accept(a, b):
                pending.setdefault(key, t)
        if len(pair) == before:
            break

    unit_of, units = {}, []
    for t in order:
        if t in partner:
            continue
        members = [t, pair[t]] if t in pair else [t]
        for m in members:
            unit_of[m] = len(units)
        units.append(members)
    deps = [{unit_of[x] for m in ms for x in names[m] if x in unit_of and unit_of[x] != unit_of[m]} for ms in units]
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
            lines.append(f"    let p{a[1:]} = {code[a]};")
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
/// `x` with the lanes whose flag is set negated.
#[inline(always)]
fn flip(x: F2, neg0: bool, neg1: bool) -> F2 { unsafe { F2(_mm_xor_pd(x.0, _mm_set_pd(if neg1 { -0.0 } else { 0.0 }, if neg0 { -0.0 } else { 0.0 }))) } }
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
