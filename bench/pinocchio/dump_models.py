"""Dumps the UR5 and the Panda (fingers locked) as Pinocchio builds them from robots/*.urdf,
two fixed-base trees (the Allegro hand from tests/robots, the Talos humanoid from
example-robot-data) and two floating ones on a free flyer (the quadruped solo12 from
tests/robots, the Talos), in a plain format that bench.cpp rebuilds through Pinocchio's C++ API
(calling the wheel's prebuilt URDF parser from code compiled with -march=native crashes: an
Eigen alignment ABI mismatch), with the tip frame. Also dumps 64 random states per robot: q (NQ
long, a random unit quaternion on a free flyer), then v, a and tau (NV each).

    python dump_models.py ROOT ERD [ROBOT ..]    # the named robots only, else all of them"""

import sys

import numpy as np
import pinocchio as pin

ROBOTS = {
    "ur5": ("{robots}/ur5.urdf", []),
    "panda": ("{robots}/panda.urdf", ["panda_finger_joint1", "panda_finger_joint2"]),
    "allegro": ("{root}/tests/robots/allegro_right_hand.urdf", []),
    "talos": ("{erd}/talos_data/robots/talos_reduced.urdf", []),
    "solo12_floating": ("{root}/tests/robots/solo12.urdf", []),
    "talos_floating": ("{erd}/talos_data/robots/talos_reduced.urdf", []),
}
# The frame dyngen's end_effector_pose and jacobian are of (see tests/fixtures); the trees have
# frame_poses and frame_jacobians instead, which this comparison leaves out.
TIPS = {"ur5": "wrist_3_link", "panda": "panda_hand"}


def main(root, erd, only):
    for name, (file, locked) in ROBOTS.items():
        # Each robot draws from a generator of its own, so that choosing robots changes no state.
        rng = np.random.default_rng([4, list(ROBOTS).index(name)])
        if only and name not in only:
            continue
        path = file.format(robots=f"{root}/robots", root=root, erd=erd)
        floating = name.endswith("_floating")
        model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
        if locked:
            model = pin.buildReducedModel(model, [model.getJointId(j) for j in locked], pin.neutral(model))
        dump(name, model, rng)

def dump(name, model, rng):
    """Prints one robot: its joints, its tip (if it has one), and 64 random states."""
    floating = name.endswith("_floating")
    print(f"robot {name} {model.njoints - 1}")
    for i in range(1, model.njoints):
        j = model.joints[i]
        short = j.shortname()
        kinds = {"JointModelRX": "RX", "JointModelRY": "RY", "JointModelRZ": "RZ",
                 "JointModelPX": "PX", "JointModelPY": "PY", "JointModelPZ": "PZ"}
        if short in kinds:
            kind = kinds[short] + " 0 0 0"
        elif short == "JointModelFreeFlyer":
            kind = "FF 0 0 0"
        elif short == "JointModelRevoluteUnaligned":
            kind = "RU " + " ".join(repr(float(x)) for x in j.extract().axis)
        else:
            raise SystemExit(f"unsupported joint {short}")
        placement = model.jointPlacements[i]
        inertia = model.inertias[i]
        values = list(placement.rotation.flatten()) + list(placement.translation)
        values += [inertia.mass] + list(inertia.lever)
        I = inertia.inertia
        values += [I[0, 0], I[0, 1], I[1, 1], I[0, 2], I[1, 2], I[2, 2]]
        print(f"joint {kind} {model.parents[i] } " + " ".join(repr(float(v)) for v in values))
    if name in TIPS:
        tip = model.frames[model.getFrameId(TIPS[name])]
        values = list(tip.placement.rotation.flatten()) + list(tip.placement.translation)
        print(f"tip {tip.parentJoint} " + " ".join(repr(float(v)) for v in values))
    lo, hi = np.maximum(model.lowerPositionLimit, -np.pi), np.minimum(model.upperPositionLimit, np.pi)
    for _ in range(64):
        q = rng.uniform(lo, hi)
        if floating:
            q[:3] = rng.uniform(-1, 1, 3)
            quat = rng.normal(size=4)
            q[3:7] = quat / np.linalg.norm(quat)
        v, a, tau = rng.uniform(-2, 2, model.nv), rng.uniform(-3, 3, model.nv), rng.uniform(-20, 20, model.nv)
        print("state " + " ".join(repr(float(x)) for x in np.concatenate([q, v, a, tau])))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], set(sys.argv[3:]))
