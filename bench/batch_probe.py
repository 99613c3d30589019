#!/usr/bin/env python3
"""Every output of a batch module against its scalar function, per state, in one program.

`cargo bench -p generated-demo --bench batch` does the same through criterion, but its scalar
figures move by up to 1.5x between runs on a shared VM, and each ratio there compares two
benchmarks measured minutes apart. This script emits one module (`dyngen emit --lanes L`),
writes a program that times each function's scalar form on 20,000 states and then its
batch form on the same states, in turn, `--rounds` times, and prints the lowest time of each
per state and their ratio. It compiles the program with rustc alone (`-C opt-level=3`, the
bench profile's level), so that the machine's instruction set is chosen by `--cpu`.

    cargo build --release -p dyngen
    bench/batch_probe.py robots/panda.urdf --tip panda_hand --lanes 8 --cpu x86-64-v3
    bench/batch_probe.py robots/ur5.urdf --lanes 8 --scalar f32 --cpu native

Arguments and results are filled with pseudo-random numbers in [-2, 2) (a xorshift), as the
criterion bench does.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

# (name, how many of q, qd and qdd/tau it takes)
FUNCTIONS = [
    ("inverse_dynamics", 3), ("mass_matrix", 1), ("forward_dynamics", 3), ("gravity", 1),
    ("coriolis", 2), ("coriolis_matrix", 2), ("christoffel", 1), ("kinetic_energy", 2),
    ("jacobian", 1), ("end_effector_pose", 1), ("mass_matrix_inverse", 1),
    ("inverse_dynamics_derivatives", 3), ("forward_dynamics_derivatives", 3),
    ("regressor", 3), ("base_regressor", 3),
]

HEAD = """#![allow(dead_code, unused)]
mod m { include!(%(module)s); }
use std::hint::black_box;
use std::time::Instant;
const N: usize = m::DOF;
const L: usize = %(lanes)d;
type R = %(real)s;
fn rnd(x: &mut u64) -> R {
    *x ^= *x << 13; *x ^= *x >> 7; *x ^= *x << 17;
    ((*x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0) as R
}
fn main() {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    let batches: Vec<[[[R; L]; N]; 3]> = (0..64)
        .map(|_| [(); 3].map(|_| std::array::from_fn(|_| std::array::from_fn(|_| rnd(&mut x))))).collect();
    let singles: Vec<[[R; N]; 3]> = batches.iter()
        .flat_map(|b| (0..L).map(move |l| b.map(|x| std::array::from_fn(|j| x[j][l])))).collect();
    let rounds: usize = std::env::args().nth(1).map(|a| a.parse().unwrap()).unwrap_or(5);
    let states = 20000;
"""

ONE = """    {
        let mut best = (f64::MAX, f64::MAX);
        for _ in 0..rounds {
            let t = Instant::now();
            for i in 0..states { let s = &singles[i %% singles.len()]; black_box(m::%(f)s(%(args)s)); }
            best.0 = best.0.min(t.elapsed().as_nanos() as f64 / states as f64);
            let t = Instant::now();
            for i in 0..states / L { let s = &batches[i %% batches.len()]; black_box(m::batch::%(f)s(%(args)s)); }
            best.1 = best.1.min(t.elapsed().as_nanos() as f64 / states as f64);
        }
        println!("| `%(f)s` | {:.1} ns | {:.1} ns | {:.2}x |", best.0, best.1, best.1 / best.0);
    }
"""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("robot")
    p.add_argument("--tip")
    p.add_argument("--lanes", type=int, default=4, choices=[4, 8])
    p.add_argument("--scalar", default="f64", choices=["f64", "f32"])
    p.add_argument("--cpu", default="native", help="rustc's -C target-cpu (x86-64-v3 for AVX2)")
    p.add_argument("--rounds", type=int, default=7)
    p.add_argument("--dyngen", default="target/release/dyngen")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as d:
        module = os.path.join(d, "module.rs")
        emit = [a.dyngen, "emit", a.robot, "--lanes", str(a.lanes), "--scalar", a.scalar, "-o", module]
        if a.tip:
            emit += ["--tip", a.tip]
        subprocess.run(emit, check=True, stderr=subprocess.DEVNULL)
        text = HEAD % {"module": json.dumps(module), "lanes": a.lanes, "real": a.scalar}
        emitted = open(module).read()
        for f, n in FUNCTIONS:
            if f"pub fn {f}(" not in emitted:
                continue
            args = ", ".join(f"black_box(&s[{k}])" for k in range(n))
            text += ONE % {"f": f, "args": args}
        text += "}\n"
        main_rs, binary = os.path.join(d, "main.rs"), os.path.join(d, "probe")
        open(main_rs, "w").write(text)
        start = time.time()
        subprocess.run(["rustc", "--edition", "2024", "-C", "opt-level=3", "-C", f"target-cpu={a.cpu}",
                        "-A", "warnings", main_rs, "-o", binary], check=True)
        print(f"{a.robot} {a.scalar} lanes {a.lanes}, -C target-cpu={a.cpu}: "
              f"compiled in {time.time() - start:.1f} s, lowest of {a.rounds} rounds")
        print("\n| function | scalar | batch per state | ratio |\n|---|---|---|---|")
        sys.stdout.flush()
        subprocess.run([binary, str(a.rounds)], check=True)


if __name__ == "__main__":
    main()
