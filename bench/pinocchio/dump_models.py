"""Dumps the UR5 and the Panda (fingers locked) as Pinocchio builds them from robots/*.urdf, and
two fixed-base trees (the Allegro hand from tests/robots, the Talos humanoid from
example-robot-data), in a plain format that bench.cpp rebuilds through Pinocchio's C++ API (calling the wheel's
prebuilt URDF parser from code compiled with -march=native crashes: an Eigen alignment ABI
mismatch), with the tip frame. Also dumps 64 random states per robot."""

import sys

import numpy as np
import pinocchio as pin

ROBOTS = {
    "ur5": ("{robots}/ur5.urdf", []),
    "panda": ("{robots}/panda.urdf", ["panda_finger_joint1", "panda_finger_joint2"]),
    "allegro": ("{root}/tests/robots/allegro_right_hand.urdf", []),
    "talos": ("{erd}/talos_data/robots/talos_reduced.urdf", []),
}
# The frame dyngen's end_effector_pose and jacobian are of (see tests/fixtures); the trees have
# frame_poses and frame_jacobians instead, which this comparison leaves out.
TIPS = {"ur5": "wrist_3_link", "panda": "panda_hand"}


def main(root, erd):
    rng = np.random.default_rng(4)
    for name, (file, locked) in ROBOTS.items():
        model = pin.buildModelFromUrdf(file.format(robots=f"{root}/robots", root=root, erd=erd))
        if locked:
            model = pin.buildReducedModel(model, [model.getJointId(j) for j in locked], pin.neutral(model))
        print(f"robot {name} {model.njoints - 1}")
        for i in range(1, model.njoints):
            j = model.joints[i]
            short = j.shortname()
            kinds = {"JointModelRX": "RX", "JointModelRY": "RY", "JointModelRZ": "RZ",
                     "JointModelPX": "PX", "JointModelPY": "PY", "JointModelPZ": "PZ"}
            if short in kinds:
                kind = kinds[short] + " 0 0 0"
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
            v, a, tau = rng.uniform(-2, 2, model.nv), rng.uniform(-3, 3, model.nv), rng.uniform(-20, 20, model.nv)
            print("state " + " ".join(repr(float(x)) for x in np.concatenate([q, v, a, tau])))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
