#!/usr/bin/env python3
"""A/B timing on a noisy machine: run two or more criterion bench binaries in turn, several
rounds, and keep each benchmark's lowest estimate.

On a shared 2-core VM the same binary's criterion medians moved by up to 1.8x between runs,
in phases of seconds to minutes, so one binary measured after another compares the phases, not
the code. Taking turns and keeping the minimum (noise only ever adds time) compares the code.

    bench/alternate.py --rounds 3 --filter 'f64 lanes' \
        old=target/bench-old/release/deps new=target/bench-x86-64-v3/release/deps

Each NAME=DIR names a folder holding one `batch-*` (or --bench NAME) criterion binary. Prints,
per benchmark, each binary's lowest time in ns, and writes them as JSON with --json FILE.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

UNIT = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6, "s": 1e9}


def binary(folder, bench):
    found = [f for f in sorted(os.listdir(folder)) if f.startswith(bench + "-") and not f.endswith(".d")]
    if not found:
        sys.exit(f"no {bench}-* binary in {folder}")
    return os.path.abspath(os.path.join(folder, found[-1]))


def run(path, filt, warm, measure, scratch):
    args = [path, "--bench"] + ([filt] if filt else []) + ["--warm-up-time", warm, "--measurement-time", measure]
    out = subprocess.run(args, cwd=scratch, capture_output=True, text=True, check=True).stdout
    times, name = {}, None
    for line in out.splitlines():
        if "time:" not in line and line.strip() and not line.startswith(" "):
            name = line.strip()
        head, _, rest = line.partition("time:")
        if rest:
            name = head.strip() or name
            m = re.search(r"\[\S+ \S+ (\S+) (\S+)", rest)
            if m and name:
                times[name] = float(m.group(1)) * UNIT[m.group(2)]
                name = None
    return times


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("binaries", nargs="+", metavar="NAME=DIR")
    p.add_argument("--bench", default="batch")
    p.add_argument("--filter", default="")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--warm-up-time", default="0.5")
    p.add_argument("--measurement-time", default="2")
    p.add_argument("--json")
    a = p.parse_args()
    bins = dict(b.split("=", 1) for b in a.binaries)
    best = {}
    with tempfile.TemporaryDirectory() as scratch:
        for r in range(a.rounds):
            for name, folder in bins.items():
                for bench, t in run(binary(folder, a.bench), a.filter, a.warm_up_time, a.measurement_time, scratch).items():
                    key = (bench, name)
                    best[key] = min(best.get(key, float("inf")), t)
                print(f"round {r + 1}/{a.rounds}: {name}", file=sys.stderr)
    for bench in sorted({b for b, _ in best}):
        print(bench + ": " + ", ".join(f"{n} {best[(bench, n)]:.1f} ns" for n in bins if (bench, n) in best))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({f"{n}|{b}": t for (b, n), t in best.items()}, f, indent=1)


if __name__ == "__main__":
    main()
