#!/usr/bin/env python3
"""A/B timing of two versions of the generated code inside one binary.

On this project's shared 2-core VM, criterion figures of byte-identical functions moved by
10-20% from one build to the next (the floating Talos's `gravity` 288 -> 327 ns, solo12's
`mass_matrix` 264 -> 322 ns): code layout, not code. `bench/alternate.py` takes turns between
separate binaries and so cannot tell that apart from a change of under about 20%. This script
puts the modules that two (or more) `dyngen` binaries emit for one robot into one Rust program,
times each function of each in turn, then builds the program again with the modules in the
reverse order and times it again; a difference that holds in both orders is the code's.

    cargo build --release -p dyngen                      # the new generator
    git worktree add /tmp/old HEAD~1 && (cd /tmp/old && \\
        CARGO_TARGET_DIR=$PWD/target/release-old cargo build --release -p dyngen)
    bench/same_binary.py robots/panda.urdf --tip panda_hand \\
        old=target/release-old/release/dyngen new=target/release/dyngen \\
        --functions inverse_dynamics:3 coriolis_matrix:2 mass_matrix:1

(The versions come before `--functions`, which takes every word after it.)

A function's arity counts its arguments: 1 is `(q)`, 2 `(q, qd)`, 3 `(q, qd, qdd)` (or tau). The
modules leave out the identification items, and the derivatives unless a function asks for
them. Prints, per function and version, the lowest time per call in ns over both orders.
"""
import argparse
import os
import subprocess
import sys

HARNESS = r"""
use std::hint::black_box;
use std::time::Instant;

/// Deterministic states in [-1, 1], a floating base's quaternion made unit.
fn states<const N: usize>(n: usize, seed: u64, floating: bool) -> Vec<[f64; N]> {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15 ^ seed;
    (0..n)
        .map(|_| {
            let mut q = [0.0; N];
            for v in q.iter_mut() {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                *v = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            }
            if floating && N >= 7 {
                let s = q[3..7].iter().map(|v| v * v).sum::<f64>().sqrt();
                q[3..7].iter_mut().for_each(|v| *v /= s);
            }
            q
        })
        .collect()
}

/// The lowest time per call over `runs` runs of `calls` calls.
fn lowest(runs: usize, mut call: impl FnMut(usize)) -> f64 {
    // About a millisecond per run, whatever the function costs.
    let start = Instant::now();
    let mut calls = 0;
    while start.elapsed().as_micros() < 1000 {
        call(calls);
        calls += 1;
    }
    let mut best = f64::MAX;
    for _ in 0..runs {
        let t = Instant::now();
        for i in 0..calls {
            call(i);
        }
        best = best.min(t.elapsed().as_nanos() as f64 / calls as f64);
    }
    best
}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("robot")
    ap.add_argument("--tip")
    ap.add_argument("--floating-base", action="store_true")
    ap.add_argument("--functions", nargs="+", required=True, help="NAME:ARITY, e.g. inverse_dynamics:3")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--runs", type=int, default=15, help="runs per function per round")
    ap.add_argument("--target-cpu", default="native")
    ap.add_argument("versions", nargs="+", metavar="NAME=DYNGEN")
    args = ap.parse_args()

    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    scratch = os.path.join(root, "target", "same-binary")
    os.makedirs(os.path.join(scratch, "src"), exist_ok=True)
    with open(os.path.join(scratch, "Cargo.toml"), "w") as f:
        f.write('[package]\nname = "same-binary"\nversion = "0.0.0"\nedition = "2021"\n\n'
                "[profile.release]\ndebug = false\n\n[workspace]\n")
    functions = []
    for spec in args.functions:
        name, _, arity = spec.partition(":")
        if arity not in ("1", "2", "3"):
            sys.exit(f"{spec}: give the arity, NAME:1, NAME:2 or NAME:3")
        functions.append((name, int(arity)))
    derivatives = any("derivatives" in name or name == "mass_matrix_inverse" for name, _ in functions)
    versions = []
    for spec in args.versions:
        name, _, binary = spec.partition("=")
        if not name.isidentifier() or not binary:
            sys.exit(f"{spec}: give NAME=PATH_TO_DYNGEN")
        out = os.path.join(scratch, "src", f"{name}.rs")
        cmd = [binary, "emit", args.robot, "--no-identification", "-o", out]
        cmd += ["--tip", args.tip] if args.tip else []
        cmd += ["--floating-base"] if args.floating_base else []
        cmd += [] if derivatives else ["--no-derivatives"]
        subprocess.run(cmd, check=True)
        versions.append(name)

    nq, nv = ("NQ", "NV") if args.floating_base else ("DOF", "DOF")
    floating = "true" if args.floating_base else "false"
    best = {}
    for n, order in enumerate((versions, versions[::-1])):
        body = ["#![allow(clippy::all)]"]
        body += [f'#[allow(dead_code)]\nmod {v} {{ include!("{v}.rs"); }}' for v in order]
        body.append(HARNESS)
        body.append("fn main() {")
        for v in order:
            body.append(f"    let q_{v} = states::<{{ {v}::{nq} }}>(64, 1, {floating});")
            body.append(f"    let v_{v} = states::<{{ {v}::{nv} }}>(64, 2, false);")
            body.append(f"    let a_{v} = states::<{{ {v}::{nv} }}>(64, 3, false);")
        body.append(f"    for _ in 0..{args.rounds} {{")
        for fn, arity in functions:
            for v in order:
                call = [f"&q_{v}[i % 64]", f"&v_{v}[i % 64]", f"&a_{v}[i % 64]"][:arity]
                call = ", ".join(f"black_box({c})" for c in call)
                body.append(f'        println!("{fn} {v} {{}}", lowest({args.runs}, |i| {{ black_box({v}::{fn}({call})); }}));')
        body.append("    }\n}")
        with open(os.path.join(scratch, "src", "main.rs"), "w") as f:
            f.write("\n".join(body) + "\n")
        env = dict(os.environ, RUSTFLAGS=f"-C target-cpu={args.target_cpu}")
        env.pop("CARGO_TARGET_DIR", None)
        subprocess.run(["cargo", "build", "--release", "-q"], cwd=scratch, env=env, check=True)
        out = subprocess.run([os.path.join(scratch, "target", "release", "same-binary")],
                             capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            fn, v, t = line.split()
            key = (fn, v, n)
            best[key] = min(best.get(key, float("inf")), float(t))
        print(f"order {' '.join(order)}: done", file=sys.stderr)

    # Per version, the lowest over both orders, then each order's.
    for fn, _ in functions:
        parts = []
        for v in versions:
            each = [best[(fn, v, n)] for n in (0, 1)]
            parts.append(f"{v} {min(each):.1f} ns ({each[0]:.1f} in the first order, {each[1]:.1f} in the second)")
        print(fn + ": " + "; ".join(parts))


if __name__ == "__main__":
    main()
