"""Rebuild a compiled tree in Pinocchio (the independent oracle) from the exported plain data."""

import numpy as np
import pinocchio as pin


def to_pinocchio(tree, gravity=(0.0, 0.0, -9.80665)):
    model = pin.Model()
    joint_ids = [0]  # pinocchio's universe is joint 0
    for i in range(len(tree.parent)):
        parent = 0 if tree.parent[i] < 0 else joint_ids[tree.parent[i] + 1]
        axis = np.asarray(tree.axis[i], float)
        if tree.jtype[i] == 1:
            jm = pin.JointModelPrismaticUnaligned(axis)
        else:
            jm = pin.JointModelRevoluteUnaligned(axis)
        placement = pin.SE3(np.asarray(tree.rotation[i]), np.asarray(tree.origin[i]))
        jid = model.addJoint(parent, jm, placement, f"j{i}")
        joint_ids.append(jid)
        inertia = pin.Inertia(float(tree.mass[i]), np.asarray(tree.com[i]), np.asarray(tree.inertia[i]))
        model.appendBodyToJoint(jid, inertia, pin.SE3.Identity())
    model.gravity = pin.Motion(np.array(gravity, float), np.zeros(3))
    return model
