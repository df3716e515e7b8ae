#!/usr/bin/env python3
"""Generate the shipped robot models under models/ (URDF + hand description).

The seed paper (Sugiuchi et al.) gives the structure of its two hands but no
dimensions; the numbers here are plausible choices for a hand "about twice the
size of a human hand, about 2.5 kg" and a Yaskawa K3S-like 6-axis arm.  They
are written once, here, so that the URDF and the hand description (TOML) never
disagree.  Run `python3 tools/gen_models.py` after changing anything; the
generated files are committed and are what saen reads.

Frames (REP 103): the hand frame (link `palm`) has its origin at the wrist,
x toward the fingers, z out of the back of the hand (dorsal), y completing a
right-handed frame.  With the palm facing down, the right hand's thumb is at +y
and the left hand's at -y.  Every finger segment frame has x along the
segment, flexion about +y (positive flexion curls the finger toward the palm,
-z), and the palmar ("front") side at -z.
"""

import math
import os

OUT = os.environ.get("SAEN_MODELS_OUT") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")

# Segment lengths (joint to joint, distal: joint to tip) and radii, metres.
FINGERS = {
    #          base x, base y(radial sign applied), lengths (prox, mid, dist), radius
    "index": (0.200, 0.060, (0.090, 0.050, 0.045), 0.015),
    "middle": (0.205, 0.020, (0.095, 0.058, 0.048), 0.015),
    "ring": (0.200, -0.020, (0.090, 0.054, 0.045), 0.015),
    "little": (0.190, -0.060, (0.072, 0.042, 0.038), 0.014),
}
SEGMENTS = ("proximal", "middle", "distal")
THUMB_SEGMENTS = ("metacarpal", "proximal", "distal")
THUMB_LENGTHS = (0.085, 0.060, 0.050)
THUMB_RADIUS = 0.016
# The thumb (right hand; the left mirrors y). Four joints, as the seed's:
# opp turns the whole thumb about `opp_axis` (palm frame) from beside the
# palm to under it; cmc swings the metacarpal about its own z (across the
# palm); mcp and ip flex the proximal and distal segments about their y.
# cmc's axis is perpendicular to the flexion axes, so opp and cmc together
# can point the flexion plane, and with it the distal pad's normal, in any
# direction: the pad can face the forefinger's and middle finger's pads
# (the old design flexed all three joints about parallel axes and could
# not). `rpy` is the thumb frame at opp = 0 relative to the palm. The values
# come from a search over the reachability test's grips (docs/hand-description.md).
THUMB = {
    "base": (0.078, 0.055, -0.032),       # under the palm's radial side, 2 mm below its face
    "opp_axis": (-0.914, -0.393, -0.097),  # mostly along the palm, tilted toward the wrist's radial side
    "rpy": (0.155, -0.206, 0.604),         # at opp = 0 the thumb points forward and 35 deg radially
    "limits": ((0.0, 1.6), (-0.8, 0.8), (0.0, 1.2), (0.0, 1.4)),
}


def thumb_design():
    """THUMB, or a design under study given as JSON in SAEN_THUMB."""
    text = os.environ.get("SAEN_THUMB")
    if not text:
        return THUMB
    import json
    t = dict(THUMB)
    t.update(json.loads(text))
    return t
PALM_SIZE = (0.200, 0.170, 0.060)  # x (length), y (width), z (thickness)
DIP_RATIO = 0.8  # distal joint = 0.8 * middle joint (coupled, URDF mimic)

# Distributed touch sensor (section 2, Fig. 2): taxel patches per hand. Each
# finger segment gets a grid on its capsule surface (`span` degrees around the
# axis, centred on `side`), each palm entry a grid on a palm face.  Grid sizes
# follow from the pitch.  right-hand: thumb, index, middle and ring fronts and
# the radial, distal part of the palm, as Fig. 2.  left-hand-arm: all five
# fingers and the palm, with what the scissors task reads (little fingertip,
# radial and dorsal sides of the index, fronts of the index and thumb tips).
TAXEL_PITCH = 0.0085  # m, along and around finger segments
PALM_PITCH = 0.0125   # m, on the palm
TAXEL_PLANS = {
    "right": {
        # finger: list of (side, span in degrees)
        "fingers": {"thumb": [("front", 180)], "index": [("front", 180)],
                    "middle": [("front", 180)], "ring": [("front", 180)]},
        # palm: list of (face, along [from, to], across [from, to])
        "palm": [("front", (0.35, 0.95), (0.5, 0.98))],
    },
    "left": {
        "fingers": {"thumb": [("front", 270)], "index": [("front", 360)],
                    "middle": [("front", 180)], "ring": [("front", 180)],
                    "little": [("front", 180)]},
        "palm": [("front", (0.05, 0.95), (0.02, 0.98))],
    },
}

# Finger servo: about 1 N m stall torque, 4 rad/s (RC servo at twice human size).
SERVO = dict(effort=1.5, velocity=4.0)
THUMB_SERVO = dict(effort=2.0, velocity=4.0)


def f(x):
    s = "%.6g" % x
    return "0" if s == "-0" else s


def v3(v):
    return " ".join(f(x) for x in v)


def cylinder_inertia(m, r, length, axis="x"):
    """Solid cylinder inertia about its centre, long axis along `axis`."""
    ia = 0.5 * m * r * r
    it = m * (3 * r * r + length * length) / 12.0
    return (ia, it, it) if axis == "x" else (it, it, ia)


def box_inertia(m, size):
    x, y, z = size
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


class Urdf:
    def __init__(self, name, doc):
        self.name = name
        self.doc = doc
        self.parts = []

    def link(self, name, mass, com, inertia, collisions=(), comment=None):
        out = []
        if comment:
            out.append("  <!-- %s -->" % comment)
        out.append('  <link name="%s">' % name)
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % v3(com))
        out.append('      <mass value="%s"/>' % f(mass))
        ixx, iyy, izz = inertia
        out.append(
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
            % (f(ixx), f(iyy), f(izz))
        )
        out.append("    </inertial>")
        for kind, origin, rpy, attrs in collisions:
            geo = " ".join('%s="%s"' % (k, v) for k, v in attrs)
            for tag in ("visual", "collision"):
                out.append("    <%s>" % tag)
                out.append('      <origin xyz="%s" rpy="%s"/>' % (v3(origin), v3(rpy)))
                out.append("      <geometry><%s %s/></geometry>" % (kind, geo))
                out.append("    </%s>" % tag)
        out.append("  </link>")
        self.parts.append("\n".join(out))

    def empty_link(self, name, mass=0.01):
        r = 0.005
        i = 0.4 * mass * r * r
        self.link(name, mass, (0, 0, 0), (i, i, i))

    def joint(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None,
              limit=None, mimic=None, damping=None):
        out = ['  <joint name="%s" type="%s">' % (name, kind)]
        out.append('    <origin xyz="%s" rpy="%s"/>' % (v3(xyz), v3(rpy)))
        out.append('    <parent link="%s"/>' % parent)
        out.append('    <child link="%s"/>' % child)
        if axis is not None:
            out.append('    <axis xyz="%s"/>' % v3(axis))
        if limit is not None:
            lo, hi, eff, vel = limit
            out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                       % (f(lo), f(hi), f(eff), f(vel)))
        if mimic is not None:
            leader, mult, off = mimic
            out.append('    <mimic joint="%s" multiplier="%s" offset="%s"/>'
                       % (leader, f(mult), f(off)))
        if damping is not None:
            out.append('    <dynamics damping="%s" friction="0"/>' % f(damping))
        out.append("  </joint>")
        self.parts.append("\n".join(out))

    def write(self, path):
        text = ['<?xml version="1.0"?>', "<!--"]
        text += ["  " + line for line in self.doc.strip().splitlines()]
        text += ["  Generated by tools/gen_models.py; edit that script, not this file.", "-->"]
        text.append('<robot name="%s">' % self.name)
        text += self.parts
        text.append("</robot>")
        with open(path, "w") as fh:
            fh.write("\n".join(text) + "\n")


def capsule_along_x(length, radius):
    """A capsule covering [0, length] along x (caps included)."""
    cyl = max(length - 2 * radius, 0.001)
    return ("capsule", (length / 2, 0, 0), (0, math.pi / 2, 0),
            [("radius", f(radius)), ("length", f(cyl))])


def add_hand(u, jp, lp, side, palm_joint, mount_parent=None, mount_xyz=(0, 0, 0)):
    """Add one hand. jp/lp: joint/link name prefixes. side: +1 right, -1 left."""
    s = side
    px, py, pz = PALM_SIZE
    palm = lp + "palm"
    segs_out = []  # finger descriptions for the hand TOML
    if palm_joint:
        # Radial part of the palm carries index, middle and thumb; the ulnar part
        # (ring, little) hinges about an axis along x (the seed's palm joint).
        radial_size = (px, py / 2, pz)
        u.link(palm, 0.95, (px / 2, s * py / 4, 0), box_inertia(0.95, radial_size),
               [("box", (px / 2, s * py / 4, 0), (0, 0, 0), [("size", v3(radial_size))])],
               comment="palm, radial half; origin at the wrist, x toward the fingers, z dorsal")
    else:
        u.link(palm, 1.3, (px / 2, 0, 0), box_inertia(1.3, PALM_SIZE),
               [("box", (px / 2, 0, 0), (0, 0, 0), [("size", v3(PALM_SIZE))])],
               comment="palm; origin at the wrist, x toward the fingers, z dorsal")
    if mount_parent is not None:
        u.joint(jp + "hand_mount", "fixed", mount_parent, palm, xyz=mount_xyz)
    hinge_x = 0.06
    # Thumb: see THUMB above for the axes and why.
    t = thumb_design()
    tb = lp + "thumb_base"
    u.empty_link(tb, 0.02)
    bx, by, bz = t["base"]
    ox, oy, oz = t["opp_axis"]
    u.joint(jp + "thumb_opp", "revolute", palm, tb, xyz=(bx, s * by, bz),
            axis=(ox * s, oy, oz * s), limit=(*t["limits"][0], THUMB_SERVO["effort"],
                                              THUMB_SERVO["velocity"]), damping=0.01)
    prev = tb
    roll, pitch, yaw = t["rpy"]
    rpy = (roll * s, pitch, yaw * s)
    offset = 0.0
    masses = (0.13, 0.08, 0.05)
    joints = ("cmc", "mcp", "ip")
    # cmc swings the thumb across the palm (about the metacarpal's own z);
    # mcp and ip flex it (about y), as on the fingers.
    axes = ((0, 0, s), (0, 1, 0), (0, 1, 0))
    segs = []
    for k, seg in enumerate(THUMB_SEGMENTS):
        link = lp + "thumb_" + seg
        length = THUMB_LENGTHS[k]
        r = THUMB_RADIUS if seg != "distal" else THUMB_RADIUS - 0.002
        m = masses[k]
        u.link(link, m, (length / 2, 0, 0), cylinder_inertia(m, r, length),
               [capsule_along_x(length, r)])
        lo, hi = t["limits"][k + 1]
        u.joint(jp + "thumb_" + joints[k], "revolute", prev, link, xyz=(offset, 0, 0),
                rpy=rpy if k == 0 else (0, 0, 0), axis=axes[k],
                limit=(lo, hi, THUMB_SERVO["effort"], THUMB_SERVO["velocity"]), damping=0.01)
        segs.append((seg, link, length, r))
        prev = link
        offset = length
    segs_out.append(("thumb", segs))
    for name, (bx, by, lengths, radius) in FINGERS.items():
        if palm_joint and name == "ring":
            ulnar = lp + "palm_ulnar"
            usize = (px - hinge_x, py / 2, pz)
            u.link(ulnar, 0.35, (usize[0] / 2, -s * py / 4, 0), box_inertia(0.35, usize),
                   [("box", (usize[0] / 2, -s * py / 4, 0), (0, 0, 0), [("size", v3(usize))])],
                   comment="ulnar part of the palm (ring and little fingers), on the palm joint")
            # Positive rotation cups the ulnar side toward the palm (-z).
            u.joint(jp + "palm_joint", "revolute", palm, ulnar, xyz=(hinge_x, 0, 0),
                    axis=(s, 0, 0), limit=(0.0, 0.6, 3.0, 3.0), damping=0.05)
        parent = palm
        base = (bx, s * by, 0.0)
        if palm_joint and name in ("ring", "little"):
            parent = lp + "palm_ulnar"
            base = (bx - hinge_x, s * by, 0.0)
        knuckle = lp + name + "_knuckle"
        u.empty_link(knuckle, 0.02)
        # Positive abduction turns the finger toward the thumb (radial).
        u.joint(jp + name + "_abd", "revolute", parent, knuckle, xyz=base, axis=(0, 0, s),
                limit=(-0.35, 0.35, SERVO["effort"], SERVO["velocity"]), damping=0.01)
        prev = knuckle
        masses = (0.10, 0.06, 0.04)
        joints = ("mcp", "pip", "dip")
        limits = ((-0.3, 1.6), (0.0, 1.75), (0.0, 1.4))
        offset = 0.0
        segs = []
        for k, seg in enumerate(SEGMENTS):
            link = lp + "%s_%s" % (name, seg)
            length = lengths[k]
            r = radius if seg != "distal" else radius - 0.002
            m = masses[k]
            u.link(link, m, (length / 2, 0, 0), cylinder_inertia(m, r, length),
                   [capsule_along_x(length, r)])
            lo, hi = limits[k]
            mimic = None
            if joints[k] == "dip":
                mimic = (jp + name + "_pip", DIP_RATIO, 0.0)
            u.joint(jp + name + "_" + joints[k], "revolute", prev, link, xyz=(offset, 0, 0),
                    axis=(0, 1, 0), limit=(lo, hi, SERVO["effort"], SERVO["velocity"]),
                    mimic=mimic, damping=0.01)
            segs.append((seg, link, length, r))
            prev = link
            offset = length
        segs_out.append((name, segs))
    return segs_out


def add_arm(u, jp, lp, parent, foot=(0, 0, 0)):
    """A Yaskawa K3S-like 6-axis arm (S, L, U, R, B, T). Returns the flange link."""
    names = ["link1", "link2", "link3", "link4", "link5", "link6"]
    links = [lp + "arm_" + n for n in names]
    # (joint, axis, origin in parent frame, limits lo, hi, effort N m, velocity rad/s)
    spec = [
        ("s", (0, 0, 1), (0, 0, 0.30), -2.96, 2.96, 120.0, 2.0),
        ("l", (0, 1, 0), (0.05, 0, 0.15), -1.57, 2.36, 120.0, 2.0),
        ("u", (0, 1, 0), (0, 0, 0.36), -2.36, 1.57, 80.0, 2.5),
        ("r", (1, 0, 0), (0.10, 0, 0.05), -3.14, 3.14, 20.0, 3.5),
        ("b", (0, 1, 0), (0.30, 0, 0), -2.09, 2.09, 20.0, 3.5),
        ("t", (1, 0, 0), (0.08, 0, 0), -3.14, 3.14, 10.0, 5.0),
    ]
    # Link bodies: (mass, capsule from, capsule to, radius)
    bodies = [
        (6.0, (0, 0, 0), (0, 0, 0.15), 0.07),
        (5.0, (0, 0, 0), (0, 0, 0.36), 0.06),
        (3.0, (0, 0, 0), (0.10, 0, 0.05), 0.05),
        (2.0, (0, 0, 0), (0.30, 0, 0), 0.045),
        (1.0, (0, 0, 0), (0.08, 0, 0), 0.04),
        (0.3, (0, 0, 0), (0.02, 0, 0), 0.035),
    ]
    prev = parent
    for k, (j, axis, origin, lo, hi, eff, vel) in enumerate(spec):
        m, a, b, r = bodies[k]
        d = [b[i] - a[i] for i in range(3)]
        length = math.sqrt(sum(x * x for x in d))
        mid = tuple((a[i] + b[i]) / 2 for i in range(3))
        # Capsule along z rotated onto the segment direction (pitch about y, then yaw).
        pitch = math.atan2(math.hypot(d[0], d[1]), d[2])
        yaw = math.atan2(d[1], d[0])
        geo = ("capsule", mid, (0, pitch, yaw), [("radius", f(r)), ("length", f(length))])
        inertia = cylinder_inertia(m, r, length, axis="x")
        u.link(links[k], m, mid, inertia, [geo])
        if k == 0:  # the arm's foot stands at `foot` on the parent link
            origin = tuple(origin[i] + foot[i] for i in range(3))
        u.joint(jp + "arm_" + j, "revolute", prev, links[k], xyz=origin, axis=axis,
                limit=(lo, hi, eff, vel), damping=0.5)
        prev = links[k]
    return prev, (0.02, 0, 0)


def taxel_patches(side, segs_out):
    """Compact patch descriptions (TOML inline tables) for one hand."""
    plan = TAXEL_PLANS[side]
    out = []
    for name, segs in segs_out:
        for face, span in plan["fingers"].get(name, []):
            for seg, _link, length, r in segs:
                # Rows are spread evenly over the capsule's profile (both caps
                # and the cylinder), whose arc length is pi r + (length - 2 r).
                profile = math.pi * r + max(length - 2 * r, 0.0)
                rows = max(2, round(profile / TAXEL_PITCH))
                cols = max(2, round(r * math.radians(span) / TAXEL_PITCH))
                out.append('{ on = "%s.%s", side = "%s", span = %d, rows = %d, cols = %d }'
                           % (name, seg, face, span, rows, cols))
    px, py, _pz = PALM_SIZE
    for face, along, across in plan["palm"]:
        rows = max(2, round(px * (along[1] - along[0]) / PALM_PITCH))
        cols = max(2, round(py * (across[1] - across[0]) / PALM_PITCH))
        out.append('{ on = "palm", side = "%s", along = [%s, %s], across = [%s, %s], '
                   'rows = %d, cols = %d }'
                   % (face, f(along[0]), f(along[1]), f(across[0]), f(across[1]), rows, cols))
    return out


def hand_toml(urdf_name, hands, header):
    out = ["# " + line if line else "#" for line in header.strip().splitlines()]
    out += ["# Generated by tools/gen_models.py; edit that script, not this file.", ""]
    out.append('urdf = "%s"' % urdf_name)
    for prefix, lp, side, segs_out in hands:
        s = 1 if side == "right" else -1
        px, py, pz = PALM_SIZE
        out.append("")
        out.append("[[hands]]")
        out.append('prefix = "%s"' % prefix)
        out.append('side = "%s"' % side)
        out.append('wrist = { link = "%spalm", point = [0.0, 0.0, 0.0], normal = [-1.0, 0.0, 0.0] }'
                   % lp)
        out.append('palm = { link = "%spalm", center = [%s, 0.0, 0.0], size = [%s, %s, %s], '
                   'front = [0.0, 0.0, -1.0], radial = [0.0, %s.0, 0.0] }'
                   % (lp, f(px / 2), f(px), f(py), f(pz), s))
        out.append("taxels = [")
        out += ["  %s," % patch for patch in taxel_patches(side, segs_out)]
        out.append("]")
        for name, segs in segs_out:
            out.append("")
            out.append("[[hands.fingers]]")
            out.append('name = "%s"' % name)
            out.append("front = [0.0, 0.0, -1.0]")
            out.append("radial = [0.0, %s.0, 0.0]" % s)
            out.append("segments = [")
            for seg, link, length, r in segs:
                out.append('  { name = "%s", link = "%s", length = %s, radius = %s },'
                           % (seg, link, f(length), f(r)))
            out.append("]")
    return "\n".join(out) + "\n"


def right_hand():
    doc = """
right-hand: the seed's new right hand (Sugiuchi et al., section 2), 17 DOF.
Four fingers of 3 DOF (abduction, MCP, PIP; the DIP joint is coupled to PIP by
a URDF mimic, ratio 0.8), a 4-DOF thumb (opposition, CMC, MCP, IP) and one palm
joint that cups the ring and little fingers toward the palm.  About twice
human size: palm 0.20 x 0.17 x 0.06 m, index finger 0.185 m, mass 2.5 kg.
Servo limits: 1.5 N m (thumb 2 N m), 4 rad/s.  The root link `palm` is the
hand frame: origin at the wrist, x toward the fingers, z dorsal, thumb at +y.
Collision shapes are capsules (urdf-rs/SDF extension: `length` is the
cylindrical part, along the shape's z axis) and boxes.
"""
    u = Urdf("right-hand", doc)
    segs = add_hand(u, "", "", +1, palm_joint=True)
    u.write(os.path.join(OUT, "right-hand.urdf"))
    with open(os.path.join(OUT, "right-hand.hand.toml"), "w") as fh:
        fh.write(hand_toml("right-hand.urdf", [("", "", "right", segs)],
                           "Hand description of right-hand.urdf: named surface locations.\n"
                           "Locations are generated per finger segment (front, back, radial,\n"
                           "ulnar) and per finger (tip); see docs/hand-description.md."))


def left_hand_arm():
    doc = """
left-hand-arm: the seed's left hand on a Yaskawa K3S-like 6-axis arm, 22 DOF.
The hand is the right hand's mirror without the palm joint (16 DOF: four
3-DOF fingers with coupled DIP joints, 4-DOF thumb); the arm has joints S
(base yaw), L (shoulder), U (elbow), R (forearm roll), B (wrist pitch), T
(wrist roll).  The root link `base_link` is fixed to the world at the arm's
foot, x forward, z up.  At q = 0 the upper arm is vertical, the forearm
horizontal and the hand points forward (+x) with its palm down and its thumb
at -y; the wrist is at (0.55, 0, 0.86) m.  Arm limits: 120/120/80/20/20/10
N m, 2-5 rad/s.  Hand as in right-hand.urdf.
"""
    u = Urdf("left-hand-arm", doc)
    u.link("base_link", 20.0, (0, 0, 0.15), (0.5, 0.5, 0.3),
           [("cylinder", (0, 0, 0.15), (0, 0, 0), [("radius", "0.1"), ("length", "0.3")])],
           comment="arm base, fixed to the world")
    flange, mount = add_arm(u, "", "", "base_link")
    segs = add_hand(u, "", "", -1, palm_joint=False, mount_parent=flange, mount_xyz=mount)
    u.write(os.path.join(OUT, "left-hand-arm.urdf"))
    with open(os.path.join(OUT, "left-hand-arm.hand.toml"), "w") as fh:
        fh.write(hand_toml("left-hand-arm.urdf", [("", "", "left", segs)],
                           "Hand description of left-hand-arm.urdf: named surface locations."))


def dual_arm():
    doc = """
dual-arm: two K3S-like arms branching from one base link, a left hand
(16 DOF) on the left arm and a right hand (17 DOF, with palm joint) on the
right arm: 6 + 16 + 6 + 17 = 45 DOF.  The seed (section 3.1) claims dual-arm
support "by assuming the first link of each arm as a branch link of base
link"; this model is that tree.  Joint and link names carry `left_` /
`right_`; locations carry `left.` / `right.`.  Arms stand at y = +/-0.3 m.
"""
    u = Urdf("dual-arm", doc)
    u.link("base_link", 40.0, (0, 0, 0.15), (1.0, 1.0, 1.0),
           [("box", (0, 0, 0.15), (0, 0, 0), [("size", "0.3 0.9 0.3")])],
           comment="shared base; both arms branch from it")
    hands = []
    for side, y in (("left", 0.3), ("right", -0.3)):
        jp = side + "_"
        flange, mount = add_arm(u, jp, jp, "base_link", foot=(0, y, 0.30))
        segs = add_hand(u, jp, jp, 1 if side == "right" else -1, palm_joint=(side == "right"),
                        mount_parent=flange, mount_xyz=mount)
        hands.append((side, jp, side, segs))
    u.write(os.path.join(OUT, "dual-arm.urdf"))
    with open(os.path.join(OUT, "dual-arm.hand.toml"), "w") as fh:
        fh.write(hand_toml("dual-arm.urdf", hands,
                           "Hand description of dual-arm.urdf: two hands, prefixed left. / right."))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    right_hand()
    left_hand_arm()
    dual_arm()
    print("wrote models/ (right-hand, left-hand-arm, dual-arm)")
