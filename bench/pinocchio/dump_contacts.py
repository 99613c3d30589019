"""Dumps solo12 and the Talos humanoid on a free flyer, as dump_models.py does, with their
contacts for bench/pinocchio/contacts.cpp: solo12's four feet as points (CONTACT_3D), the Talos's
two soles as surfaces (CONTACT_6D), each a `contact` line with its type (3 or 6), parent joint
and placement in it. 64 random states per robot, as dump_models.py draws them.

    python dump_contacts.py ROOT ERD"""

import sys

import numpy as np
import pinocchio as pin

import dump_models

CONTACTS = {
    "solo12_floating": (3, ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]),
    "talos_floating": (6, ["left_sole_link", "right_sole_link"]),
}


def main(root, erd):
    for name, (kind, frames) in CONTACTS.items():
        file, _ = dump_models.ROBOTS[name]
        path = file.format(robots=f"{root}/robots", root=root, erd=erd)
        model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
        rng = np.random.default_rng([43, list(CONTACTS).index(name)])
        dump_models.dump(name, model, rng)
        for frame in frames:
            f = model.frames[model.getFrameId(frame, pin.FrameType.BODY)]
            numbers = list(f.placement.rotation.flatten()) + list(f.placement.translation)
            print(f"contact {kind} {f.parentJoint} " + " ".join(repr(float(x)) for x in numbers))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
