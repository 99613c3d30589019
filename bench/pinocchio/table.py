"""Prints the side-by-side table from bench's output and criterion's."""

import re
import sys

ROWS = [
    ("inverse_dynamics", "rnea_native", "rnea_codegen"),
    ("mass_matrix", "crba_native", "crba_codegen"),
    ("forward_dynamics", "aba_native", "aba_codegen"),
    ("gravity", "gravity_native", None),
    ("coriolis_matrix", "coriolis_matrix_native", None),
    ("end_effector_pose", "pose_native", None),
    ("jacobian", "jacobian_native", None),
    ("regressor", "regressor_native", None),
    ("inverse_dynamics_derivatives", "rnea_derivatives_native", "rnea_derivatives_codegen"),
    ("forward_dynamics_derivatives", "aba_derivatives_native", "aba_derivatives_codegen"),
    ("mass_matrix_inverse", "minv_native", "minv_codegen"),
    ("base_regressor", "regressor_native", None),
    ("centroidal_momentum_matrix", "centroidal_map_native", None),
    # contacts.sh's (contacts.cpp): Pinocchio's code generation has none of them.
    ("contact_dynamics", "contact_dynamics_native", None),
    ("impulse_dynamics", "impulse_dynamics_native", None),
    ("contact_dynamics_derivatives", "contact_dynamics_derivatives_native", None),
    ("impulse_dynamics_derivatives", "impulse_dynamics_derivatives_native", None),
]


def criterion(path):
    out, cur = {}, None
    unit = {"ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6}
    for line in open(path):
        m = re.match(r"^(\w+)/(\w+)\s*(time:\s+\[\S+ \S+ (\S+) (\S+))?", line.strip())
        if m and m.group(3):
            out[(m.group(1), m.group(2))] = float(m.group(4)) * unit[m.group(5)]
        elif m:
            cur = (m.group(1), m.group(2))
        else:
            t = re.search(r"time:\s+\[\S+ \S+ (\S+) (\S+)", line)
            if t and cur:
                out[cur] = float(t.group(1)) * unit[t.group(2)]
    return out


def main(pin_path, ours_path):
    pin = {}
    for line in open(pin_path):
        robot, what, ns = line.split()
        pin[(robot, what)] = float(ns)
    ours = criterion(ours_path)
    print("| robot | function | dyngen | Pinocchio native | ratio | Pinocchio codegen | ratio |")
    print("|---|---|---|---|---|---|---|")
    # The floating Talos without friction (criterion's `talos_floating_frictionless`): against
    # the same Pinocchio figures, whose rnea and aba leave friction out.
    robots = [(r, r) for r in ("ur5", "panda", "allegro", "talos", "solo12_floating", "talos_floating")]
    robots.append(("talos_floating", "talos_floating_frictionless"))
    for robot, group in robots:
        for ours_fn, native, codegen in ROWS:
            if (robot, native) not in pin or (group, ours_fn) not in ours and group != robot:
                continue
            o = ours.get((group, ours_fn))
            n = pin.get((robot, native))
            c = pin.get((robot, codegen)) if codegen else None
            cell = lambda v: f"{v:.0f} ns" if v else "-"
            ratio = lambda a, b: f"{a / b:.2f}x" if a and b else "-"
            print(f"| {group} | {ours_fn} | {cell(o)} | {cell(n)} | {ratio(o, n)} | {cell(c)} | {ratio(o, c)} |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
