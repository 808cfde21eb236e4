#!/usr/bin/env python3
"""Writes the URDF files of the robots shipped with ompl_mgs, and the STL meshes of the meshed Panda.

The kinematic data (joint origins, axes, limits, velocities) are the manufacturers' published values; the
collision geometry is our own covering of each link by primitives (see docs/robots.md). Run from anywhere:
    /usr/bin/python3 robots/generate_robots.py
The output is deterministic (same bytes on every run); the generated files are committed.
"""
import math
import os
import struct

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(v):
    """Short, exact-enough decimal text for a number (no -0)."""
    if abs(v) < 1e-12:
        v = 0.0
    return ("%.10f" % v).rstrip("0").rstrip(".")


def vec(values):
    return " ".join(fmt(v) for v in values)


def rpy_from_matrix(r):
    """Fixed-axis roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll), as URDF uses."""
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(r[2, 1], r[2, 2])
        yaw = math.atan2(r[1, 0], r[0, 0])
    else:
        roll = math.atan2(-r[1, 2], r[1, 1])
        yaw = 0.0
    return roll, pitch, yaw


def rotation_z_to(direction):
    """A rotation taking the z axis onto direction (fixed choice for the free angle)."""
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, d))
    if c > 1 - 1e-12:
        return np.eye(3)
    if c < -1 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    axis = np.cross(z, d)
    s = np.linalg.norm(axis)
    axis = axis / s
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    angle = math.atan2(s, c)
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


# ---- shapes: ("capsule"|"cylinder", p1, p2, r), ("box", center, size), ("sphere", center, r) -----------------

def shape_origin(shape):
    """(xyz, rpy) of the shape frame in the link frame, and the primitive's parameters."""
    kind = shape[0]
    if kind in ("capsule", "cylinder"):
        p1, p2, r = np.array(shape[1], float), np.array(shape[2], float), shape[3]
        rot = rotation_z_to(p2 - p1)
        return (p1 + p2) / 2, rpy_from_matrix(rot), {"radius": r, "length": float(np.linalg.norm(p2 - p1))}
    if kind == "box":
        return np.array(shape[1], float), (0.0, 0.0, 0.0), {"size": shape[2]}
    if kind == "sphere":
        return np.array(shape[1], float), (0.0, 0.0, 0.0), {"radius": shape[2]}
    raise ValueError(kind)


def primitive_xml(kind, params):
    if kind == "box":
        return '<box size="%s"/>' % vec(params["size"])
    if kind == "sphere":
        return '<sphere radius="%s"/>' % fmt(params["radius"])
    return '<%s radius="%s" length="%s"/>' % (kind, fmt(params["radius"]), fmt(params["length"]))


# ---- tessellation (vertices pushed out so that the mesh covers the primitive) --------------------------------

def ring(radius, z, n):
    return [(radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n), z) for k in range(n)]


# STL stores float32: grow every mesh by 10 micrometres so that rounding never leaves a primitive point outside.
GROW = 1e-5


def tessellate(kind, params, n=16, m=4):
    """Triangles (lists of 3 points) of a primitive in its own frame, covering the primitive."""
    tris = []
    if kind == "box":
        sx, sy, sz = [s / 2 + GROW for s in params["size"]]
        c = [(x, y, z) for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)]
        faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        for a, b, cc, d in faces:
            tris.append((c[a], c[b], c[cc]))
            tris.append((c[a], c[cc], c[d]))
        return tris
    if kind == "cylinder":
        r = params["radius"] / math.cos(math.pi / n) + GROW
        h = params["length"] / 2 + GROW
        bottom, top = ring(r, -h, n), ring(r, h, n)
        for k in range(n):
            k2 = (k + 1) % n
            tris.append((bottom[k], bottom[k2], top[k2]))
            tris.append((bottom[k], top[k2], top[k]))
            tris.append(((0, 0, -h), bottom[k2], bottom[k]))
            tris.append(((0, 0, h), top[k], top[k2]))
        return tris
    # capsule and sphere: latitude rings; a sphere is a capsule of zero length
    h = params.get("length", 0.0) / 2
    # A triangle with vertices on a sphere of radius R lies at R cos(rho) from its centre, rho the triangle's
    # angular circumradius, at most half the diagonal of a (pi/(2m) x 2pi/n) latitude-longitude cell.
    rho = math.hypot(math.pi / (4 * m), math.pi / n)
    r = params["radius"] / math.cos(rho) + GROW
    rings = []
    for i in range(1, m + 1):  # lower hemisphere, from the pole up
        a = math.pi / 2 * i / m
        rings.append(ring(r * math.sin(a), -h - r * math.cos(a), n))
    for i in range(m, 0, -1):  # upper hemisphere, down from the pole
        a = math.pi / 2 * i / m
        rings.append(ring(r * math.sin(a), h + r * math.cos(a), n))
    south, north = (0, 0, -h - r), (0, 0, h + r)
    for k in range(n):
        k2 = (k + 1) % n
        tris.append((south, rings[0][k2], rings[0][k]))
        tris.append((north, rings[-1][k], rings[-1][k2]))
    for i in range(len(rings) - 1):
        lo, hi = rings[i], rings[i + 1]
        for k in range(n):
            k2 = (k + 1) % n
            tris.append((lo[k], lo[k2], hi[k2]))
            tris.append((lo[k], hi[k2], hi[k]))
    return tris


def write_stl(path, triangles):
    with open(path, "wb") as f:
        f.write(b"ompl_mgs tessellated primitive".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            a, b, c = np.array(a), np.array(b), np.array(c)
            normal = np.cross(b - a, c - a)
            length = np.linalg.norm(normal)
            normal = normal / length if length > 0 else normal
            f.write(struct.pack("<12fH", *normal, *a, *b, *c, 0))


# ---- URDF writing ---------------------------------------------------------------------------------------------

def link_xml(name, shapes, mesh_dir=None, package=None):
    lines = ['  <link name="%s">' % name]
    for k, shape in enumerate(shapes):
        xyz, rpy, params = shape_origin(shape)
        kind = shape[0]
        if mesh_dir is None:
            geometry = primitive_xml(kind, params)
        else:
            filename = "%s_%d.stl" % (name, k)
            write_stl(os.path.join(mesh_dir, filename), tessellate(kind, params))
            geometry = '<mesh filename="package://%s/meshes/%s"/>' % (package, filename)
        lines.append('    <collision>')
        lines.append('      <origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy)))
        lines.append('      <geometry>%s</geometry>' % geometry)
        lines.append('    </collision>')
    lines.append('  </link>')
    return "\n".join(lines)


def joint_xml(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limit=None, mimic=None):
    lines = ['  <joint name="%s" type="%s">' % (name, kind),
             '    <parent link="%s"/>' % parent,
             '    <child link="%s"/>' % child,
             '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy))]
    if axis is not None:
        lines.append('    <axis xyz="%s"/>' % vec(axis))
    if limit is not None:
        lower, upper, effort, velocity = limit
        if lower is None:
            lines.append('    <limit effort="%s" velocity="%s"/>' % (fmt(effort), fmt(velocity)))
        else:
            lines.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                         % (fmt(lower), fmt(upper), fmt(effort), fmt(velocity)))
    if mimic is not None:
        lines.append('    <mimic joint="%s" multiplier="1" offset="0"/>' % mimic)
    lines.append('  </joint>')
    return "\n".join(lines)


def write_urdf(path, name, comment, links, joints, mesh_dir=None, package=None):
    parts = ['<?xml version="1.0"?>', '<!-- %s -->' % comment, '<robot name="%s">' % name]
    for link_name, shapes in links:
        parts.append(link_xml(link_name, shapes, mesh_dir, package))
    for joint in joints:
        parts.append(joint_xml(**joint))
    parts.append('</robot>')
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


# ---- Franka Emika Panda ---------------------------------------------------------------------------------------
# Kinematics: Franka's published DH table (d1 0.333, d3 0.316, a4 0.0825, a5 -0.0825, d5 0.384, a7 0.088,
# flange 0.107), joint limits and maximum joint velocities from the Franka Control Interface documentation.
# Geometry: capsules around each link segment and joint housing, written in the link frames below.
PI = math.pi
PANDA_LIMITS = [(-2.8973, 2.8973, 87, 2.1750), (-1.7628, 1.7628, 87, 2.1750), (-2.8973, 2.8973, 87, 2.1750),
                (-3.0718, -0.0698, 87, 2.1750), (-2.8973, 2.8973, 12, 2.6100), (-0.0175, 3.7525, 12, 2.6100),
                (-2.8973, 2.8973, 12, 2.6100)]
PANDA_ORIGINS = [((0, 0, 0.333), (0, 0, 0)), ((0, 0, 0), (-PI / 2, 0, 0)), ((0, -0.316, 0), (PI / 2, 0, 0)),
                 ((0.0825, 0, 0), (PI / 2, 0, 0)), ((-0.0825, 0.384, 0), (-PI / 2, 0, 0)),
                 ((0, 0, 0), (PI / 2, 0, 0)), ((0.088, 0, 0), (PI / 2, 0, 0))]
PANDA_GEOMETRY = {
    "panda_link0": [("cylinder", (0, 0, 0.005), (0, 0, 0.14), 0.09), ("box", (-0.07, 0, 0.055), (0.16, 0.18, 0.09))],
    "panda_link1": [("capsule", (0, 0, -0.19), (0, 0, -0.02), 0.075)],
    "panda_link2": [("capsule", (0, 0, -0.06), (0, 0, 0.06), 0.07), ("capsule", (0, -0.04, 0), (0, -0.2, 0), 0.07)],
    "panda_link3": [("capsule", (0, 0, -0.13), (0, 0, -0.03), 0.065),
                    ("capsule", (0.0825, -0.05, 0), (0.0825, 0.05, 0), 0.065)],
    "panda_link4": [("capsule", (0, 0, -0.05), (0, 0, 0.05), 0.065),
                    ("capsule", (-0.0825, 0.05, 0), (-0.0825, 0.12, 0), 0.06)],
    "panda_link5": [("capsule", (0, 0, -0.27), (0, 0, -0.05), 0.035), ("capsule", (0, 0, -0.05), (0, 0, 0.0), 0.055)],
    "panda_link6": [("capsule", (0, 0, -0.04), (0, 0, 0.02), 0.055), ("capsule", (0.0, 0, 0), (0.088, 0, 0), 0.05)],
    "panda_link7": [("capsule", (0, 0, 0.0), (0, 0, 0.07), 0.045),
                    ("capsule", (0.03, 0.03, 0.08), (0.06, 0.06, 0.08), 0.03)],
    "panda_link8": [],
    "panda_hand": [("box", (0, 0, 0.036), (0.04, 0.2, 0.064))],
    "panda_leftfinger": [("box", (0, 0.0105, 0.027), (0.02, 0.02, 0.052))],
    "panda_rightfinger": [("box", (0, -0.0105, 0.027), (0.02, 0.02, 0.052))],
}


def panda(mesh_dir=None):
    links = [(name, PANDA_GEOMETRY[name]) for name in
             ["panda_link%d" % i for i in range(9)] + ["panda_hand", "panda_leftfinger", "panda_rightfinger"]]
    joints = []
    for i in range(7):
        xyz, rpy = PANDA_ORIGINS[i]
        joints.append(dict(name="panda_joint%d" % (i + 1), kind="revolute", parent="panda_link%d" % i,
                           child="panda_link%d" % (i + 1), xyz=xyz, rpy=rpy, axis=(0, 0, 1), limit=PANDA_LIMITS[i]))
    joints.append(dict(name="panda_joint8", kind="fixed", parent="panda_link7", child="panda_link8",
                       xyz=(0, 0, 0.107)))
    joints.append(dict(name="panda_hand_joint", kind="fixed", parent="panda_link8", child="panda_hand",
                       rpy=(0, 0, -PI / 4)))
    joints.append(dict(name="panda_finger_joint1", kind="prismatic", parent="panda_hand", child="panda_leftfinger",
                       xyz=(0, 0, 0.0584), axis=(0, 1, 0), limit=(0.0, 0.04, 20, 0.2)))
    joints.append(dict(name="panda_finger_joint2", kind="prismatic", parent="panda_hand",
                       child="panda_rightfinger", xyz=(0, 0, 0.0584), axis=(0, -1, 0), limit=(0.0, 0.04, 20, 0.2),
                       mimic="panda_finger_joint1"))
    return links, joints


# ---- Clearpath Ridgeback with a Universal Robots UR10e --------------------------------------------------------
# Base: x, y prismatic and theta continuous joints (holonomic base), body box 0.96 x 0.793 m, top at 0.296 m.
# Arm: UR10e published DH (d1 0.1807, a2 -0.6127, a3 -0.57155, d4 0.17415, d5 0.11985, d6 0.11655; alpha pi/2, 0,
# 0, pi/2, -pi/2, 0); joint i's origin is the constant part Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) of the DH chain.
UR_D1, UR_A2, UR_A3, UR_D4, UR_D5, UR_D6 = 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655
UR_LIMITS = [(-2 * PI, 2 * PI, 330, 2.0944), (-2 * PI, 2 * PI, 330, 2.0944), (-PI, PI, 150, 3.1416),
             (-2 * PI, 2 * PI, 56, 3.1416), (-2 * PI, 2 * PI, 56, 3.1416), (-2 * PI, 2 * PI, 56, 3.1416)]
UR_NAMES = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
UR_LINKS = ["ur_base_link", "ur_shoulder_link", "ur_upper_arm_link", "ur_forearm_link", "ur_wrist_1_link",
            "ur_wrist_2_link", "ur_wrist_3_link"]
UR_ORIGINS = [((0, 0, UR_D1), (0, 0, 0)), ((0, 0, 0), (PI / 2, 0, 0)), ((UR_A2, 0, 0), (0, 0, 0)),
              ((UR_A3, 0, UR_D4), (0, 0, 0)), ((0, -UR_D5, 0), (PI / 2, 0, 0)), ((0, UR_D6, 0), (-PI / 2, 0, 0))]
RIDGEBACK_TOP = 0.296
UR_GEOMETRY = {
    "ur_base_link": [("cylinder", (0, 0, 0), (0, 0, 0.1), 0.095)],
    "ur_shoulder_link": [("capsule", (0, 0, -0.08), (0, 0, 0), 0.09), ("capsule", (0, 0, 0), (0, -0.18, 0), 0.085)],
    "ur_upper_arm_link": [("capsule", (-0.05, 0, 0.176), (UR_A2 + 0.05, 0, 0.176), 0.062),
                          ("capsule", (UR_A2, 0, 0.176), (UR_A2, 0, 0.05), 0.075)],
    "ur_forearm_link": [("capsule", (-0.05, 0, 0.045), (UR_A3 + 0.05, 0, 0.045), 0.05)],
    "ur_wrist_1_link": [("capsule", (0, 0, -0.12), (0, 0, 0), 0.05)],
    "ur_wrist_2_link": [("capsule", (0, 0, -0.05), (0, 0, 0.0), 0.05), ("capsule", (0, 0, 0), (0, 0.07, 0), 0.05)],
    "ur_wrist_3_link": [("cylinder", (0, 0, -0.045), (0, 0, 0), 0.046)],
}


def ridgeback_ur10e():
    links = [("odom", []), ("base_x_link", []), ("base_y_link", []),
             ("base_link", [("box", (0, 0, 0.02 + (RIDGEBACK_TOP - 0.02) / 2), (0.96, 0.793, RIDGEBACK_TOP - 0.02))])]
    links += [(name, UR_GEOMETRY[name]) for name in UR_LINKS] + [("tool0", [])]
    joints = [dict(name="base_x", kind="prismatic", parent="odom", child="base_x_link", axis=(1, 0, 0),
                   limit=(-5, 5, 1000, 1.1)),
              dict(name="base_y", kind="prismatic", parent="base_x_link", child="base_y_link", axis=(0, 1, 0),
                   limit=(-5, 5, 1000, 1.1)),
              dict(name="base_theta", kind="continuous", parent="base_y_link", child="base_link", axis=(0, 0, 1),
                   limit=(None, None, 1000, 2.0)),
              dict(name="ur_mount_joint", kind="fixed", parent="base_link", child="ur_base_link",
                   xyz=(0, 0, RIDGEBACK_TOP))]
    for i in range(6):
        xyz, rpy = UR_ORIGINS[i]
        joints.append(dict(name=UR_NAMES[i] + "_joint", kind="revolute", parent=UR_LINKS[i], child=UR_LINKS[i + 1],
                           xyz=xyz, rpy=rpy, axis=(0, 0, 1), limit=UR_LIMITS[i]))
    joints.append(dict(name="tool0_joint", kind="fixed", parent="ur_wrist_3_link", child="tool0"))
    return links, joints


# ---- planar 3-link arm ------------------------------------------------------------------------------------------
PLANAR_LENGTHS = (0.4, 0.3, 0.2)


def planar_arm():
    links = [("base_link", [("box", (0, 0, 0), (0.1, 0.1, 0.05))])]
    for i, length in enumerate(PLANAR_LENGTHS):
        links.append(("link%d" % (i + 1), [("capsule", (0.04, 0, 0), (length - 0.04, 0, 0), 0.025)]))
    links.append(("tip", []))
    joints = []
    parent = "base_link"
    offset = 0.0
    for i, length in enumerate(PLANAR_LENGTHS):
        joints.append(dict(name="joint%d" % (i + 1), kind="revolute", parent=parent, child="link%d" % (i + 1),
                           xyz=(offset, 0, 0), axis=(0, 0, 1), limit=(-3.1, 3.1, 10, 1.0)))
        parent, offset = "link%d" % (i + 1), length
    joints.append(dict(name="tip_joint", kind="fixed", parent=parent, child="tip", xyz=(offset, 0, 0)))
    return links, joints


def main():
    links, joints = panda()
    write_urdf(os.path.join(HERE, "panda", "panda.urdf"), "panda",
               "Franka Emika Panda, collision geometry as capsules and boxes (generated by robots/generate_robots.py)",
               links, joints)
    mesh_dir = os.path.join(HERE, "panda", "meshes")
    os.makedirs(mesh_dir, exist_ok=True)
    write_urdf(os.path.join(HERE, "panda", "panda_mesh.urdf"), "panda",
               "Franka Emika Panda, the primitives of panda.urdf tessellated into STL meshes (generated by "
               "robots/generate_robots.py)", links, joints, mesh_dir, "panda")
    links, joints = ridgeback_ur10e()
    write_urdf(os.path.join(HERE, "ridgeback_ur10e", "ridgeback_ur10e.urdf"), "ridgeback_ur10e",
               "Clearpath Ridgeback base (x, y, theta joints) with a UR10e (generated by robots/generate_robots.py)",
               links, joints)
    links, joints = planar_arm()
    write_urdf(os.path.join(HERE, "planar_arm", "planar_arm.urdf"), "planar_arm",
               "Planar 3-link arm, links 0.4, 0.3, 0.2 m, joints about z (generated by robots/generate_robots.py)",
               links, joints)


if __name__ == "__main__":
    main()
