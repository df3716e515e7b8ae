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


# --- The LEAP hand -----------------------------------------------------------
# 16 Dynamixel XC330 servos, IDs 0-15 (docs/hardware.md). The joint positions and
# axes are those of the LEAP hand's published URDF (leap_hand/robot.urdf, numbers in
# ../shared notes: joint origins and rpy, all axes 0 0 -1, limits, masses), computed
# here at q = 0 and re-expressed in link frames of saen's convention: every finger
# link has x along the finger, flexion about +y (positive closes toward -z, the
# palmar side), so at q = 0 every finger frame is parallel to the palm frame. The
# motion is the same as LEAP's (same joint positions, axes, zeros and signs); only
# the link frames differ, so the rpy chains disappear. The palm frame is LEAP's
# `palm_lower` frame, which already is REP 103 for a hand: x toward the fingers, z
# dorsal, y toward the thumb.
LEAP_FINGER = (  # (joint, parent -> child origin xyz, rpy) in LEAP's frames
    ("mcp", (-0.00710, 0.02306, -0.01872), (math.pi / 2, math.pi / 2, 0)),
    ("abd", (-0.01220, 0.03810, 0.01450), (-math.pi / 2, 0, math.pi / 2)),
    ("pip", (0.01500, 0.01430, -0.01300), (math.pi / 2, -math.pi / 2, 0)),
    ("dip", (0, -0.03610, 0.00020), (0, 0, 0)),
)
LEAP_FINGER_BASE_Y = {"index": 0.02306, "middle": -0.02239, "ring": -0.06784}
LEAP_THUMB = (
    ("opp", (-0.06940, -0.00124, -0.02162), (0, math.pi / 2, 0)),
    ("rot", (0, 0.01430, -0.01300), (math.pi / 2, -math.pi / 2, 0)),
    ("mcp", (0, 0.01450, -0.01700), (-math.pi / 2, 0, 0)),
    ("ip", (0, 0.04660, 0.00020), (0, 0, math.pi)),
)
# LEAP joint name (= servo ID) per saen DOF; limits (rad) from the URDF.
LEAP_IDS = {
    "index": {"mcp": 1, "abd": 0, "pip": 2, "dip": 3},
    "middle": {"mcp": 5, "abd": 4, "pip": 6, "dip": 7},
    "ring": {"mcp": 9, "abd": 8, "pip": 10, "dip": 11},
    "thumb": {"opp": 12, "rot": 13, "mcp": 14, "ip": 15},
}
LEAP_LIMITS = {
    "mcp": (-0.314, 2.23), "abd": (-1.047, 1.047), "pip": (-0.506, 1.885), "dip": (-0.366, 2.042),
    "thumb_opp": (-0.349, 2.094), "thumb_rot": (-0.47, 2.443), "thumb_mcp": (-1.20, 1.90),
    "thumb_ip": (-1.34, 1.88),
}
LEAP_SERVO = dict(effort=0.95, velocity=8.48)
# Link names, masses (kg, the URDF's) and saen segment names per joint's child link.
# LEAP: mcp_joint, pip, dip, fingertip; thumb: pip_4 (a pip), thumb_pip, thumb_dip,
# thumb_fingertip.
LEAP_FINGER_LINKS = (("proximal", 0.044), ("knuckle", 0.032), ("middle", 0.037), ("distal", 0.016))
LEAP_THUMB_LINKS = (("base", 0.032), ("knuckle", 0.003), ("proximal", 0.038), ("distal", 0.049))
# Fingertip lengths (DIP / IP axis to the tip) are not in the URDF's joints (the tip
# is mesh): estimates of the printed fingertips, measure yours.
LEAP_TIP = {"finger": 0.048, "thumb": 0.058}
# Primitive shapes sized to the links: XC330 servos are 20 x 34 x 26 mm, so a
# servo-carrying segment is a capsule of radius 12 mm (11 mm for the printed tips).
LEAP_RADIUS = {"segment": 0.012, "tip": 0.011}
# The palm (palm frame): the servo layer's thickness, from the wrist to the finger
# knuckles and across all three fingers, as two boxes: the knuckle part over the whole
# width and the heel ulnar of the thumb, which lies beside the heel (its servos at
# x = -0.094 ... -0.070 m, y > 0.007 m). The hand description's palm is their bounding box.
LEAP_PALM = {"lo": (-0.105, -0.082, -0.036), "hi": (0.005, 0.036, 0.004), "mass": 0.237,
             "heel_x": -0.066, "heel_y": 0.004}


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def mat_t(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rpy_mat(r, p, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p),
                              math.cos(y), math.sin(y))
    rx = [[1, 0, 0], [0, cr, -sr], [0, sr, cr]]
    ry = [[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]
    rz = [[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]
    return mat_mul(rz, mat_mul(ry, rx))


def mat_rpy(m):
    """URDF roll-pitch-yaw (R = Rz Ry Rx) of a rotation matrix."""
    pitch = math.asin(max(-1.0, min(1.0, -m[2][0])))
    roll = math.atan2(m[2][1], m[2][2])
    yaw = math.atan2(m[1][0], m[0][0])
    return (roll, pitch, yaw)


def clean(v, eps=1e-9):
    return tuple(0.0 if abs(x) < eps else round(x, 6) for x in v)


def leap_chain(base, chain):
    """World (palm-frame) position and axis of each joint of a LEAP chain at q = 0."""
    rot = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    pos = [0.0, 0.0, 0.0]
    out = []
    for k, (name, xyz, rpy) in enumerate(chain):
        if k == 0:
            xyz = base
        d = mat_vec(rot, xyz)
        pos = [pos[i] + d[i] for i in range(3)]
        rot = mat_mul(rot, rpy_mat(*rpy))
        out.append((name, pos, mat_vec(rot, (0, 0, -1))))
    return out


def leap_hand():
    doc = """
leap-hand: the LEAP hand (right), 16 DOF, one Dynamixel XC330 per joint (IDs 0-15).
Index, middle and ring fingers of 4 joints each (MCP flexion, MCP sideways, PIP,
DIP) and a 4-joint thumb (opp swings it under the palm, rot turns it about its own
length, mcp and ip flex it). Joint positions, axes, limits (effort 0.95 N m,
8.48 rad/s) and masses are the LEAP URDF's; link frames are saen's (x along the
finger, flexion about +y, palmar side -z), so the joint zeros and signs are LEAP's:
0 = flat, positive closes. The root link `palm` is LEAP's palm_lower frame: x toward
the fingers, z dorsal, thumb at +y; its origin is near the index knuckle, the wrist
is at x = -0.105 m. Collision shapes are primitives sized to the links (capsules of
the servo segments, boxes of the servo blocks, the palm box), not LEAP's meshes.
"""
    u = Urdf("leap-hand", doc)
    lo, hi = LEAP_PALM["lo"], LEAP_PALM["hi"]
    size = tuple(hi[i] - lo[i] for i in range(3))
    center = tuple((hi[i] + lo[i]) / 2 for i in range(3))
    boxes = []
    for b_lo, b_hi in (((LEAP_PALM["heel_x"], lo[1], lo[2]), hi),
                       (lo, (LEAP_PALM["heel_x"], LEAP_PALM["heel_y"], hi[2]))):
        b_size = tuple(b_hi[i] - b_lo[i] for i in range(3))
        b_center = tuple((b_hi[i] + b_lo[i]) / 2 for i in range(3))
        boxes.append(("box", b_center, (0, 0, 0), [("size", v3(b_size))]))
    u.link("palm", LEAP_PALM["mass"], center, box_inertia(LEAP_PALM["mass"], size), boxes,
           comment="palm (LEAP palm_lower); x toward the fingers, z dorsal, thumb at +y")
    fingers = []
    # Thumb first (as the saen hands), then index, middle, ring.
    thumb = leap_chain(LEAP_THUMB[0][1], LEAP_THUMB)
    tip = LEAP_TIP["thumb"]
    # Thumb link frames: x along the thumb (+y of the palm at q = 0), flexion about +y
    # of the link (-z of the palm), palmar side -z of the link (+x of the palm).
    r_thumb = mat_t([[0, 1, 0], [0, 0, -1], [-1, 0, 0]])
    fingers.append(("thumb", leap_links(u, "thumb", thumb, r_thumb, LEAP_THUMB_LINKS, tip)))
    for name in ("index", "middle", "ring"):
        base = (LEAP_FINGER[0][1][0], LEAP_FINGER_BASE_Y[name], LEAP_FINGER[0][1][2])
        chain = leap_chain(base, LEAP_FINGER)
        ident = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        fingers.append((name, leap_links(u, name, chain, ident, LEAP_FINGER_LINKS,
                                         LEAP_TIP["finger"])))
    u.write(os.path.join(OUT, "leap-hand.urdf"))
    with open(os.path.join(OUT, "leap-hand.hand.toml"), "w") as fh:
        fh.write(leap_hand_toml(fingers))


def leap_links(u, finger, chain, rot, links, tip):
    """Links and joints of one LEAP finger; returns its hand-description segments."""
    rt = mat_t(rot)
    parent, parent_pos, parent_rot = "palm", (0.0, 0.0, 0.0), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    segs = []
    for k, (joint, pos, axis) in enumerate(chain):
        seg, mass = links[k]
        link = "%s_%s" % (finger, seg)
        # What the link reaches: the next joint, or the tip along x.
        if k + 1 < len(chain):
            reach = clean(mat_vec(rt, [chain[k + 1][1][i] - pos[i] for i in range(3)]))
        else:
            reach = (tip, 0.0, 0.0)
        # A link reaching at least a servo's length along x is a capsule on the finger's
        # line (offsets of the next axis below a millimetre or inside the servo block);
        # a shorter one is the block between two offset axes.
        straight = abs(reach[1]) < 0.001 and abs(reach[2]) < 0.001
        if straight or reach[0] >= 2 * LEAP_RADIUS["segment"]:
            r = LEAP_RADIUS["tip"] if k + 1 == len(chain) else LEAP_RADIUS["segment"]
            length = reach[0]
            shape = capsule_along_x(length, r)
            inertia = cylinder_inertia(mass, r, length)
            com = (length / 2, 0, 0)
            segs.append((seg, link, length, r))
        else:
            # A servo block between two offset axes: a box around the joint-to-joint line.
            com = tuple(x / 2 for x in reach)
            bsize = tuple(max(abs(x) + 0.012, 0.024) for x in reach)
            shape = ("box", com, (0, 0, 0), [("size", v3(bsize))])
            inertia = box_inertia(mass, bsize)
        u.link(link, mass, com, inertia, [shape])
        pr = mat_t(parent_rot)
        origin = clean(mat_vec(pr, [pos[i] - parent_pos[i] for i in range(3)]))
        jrpy = clean(mat_rpy(mat_mul(pr, rot)))
        dof = "%s_%s" % (finger, joint)
        lim = LEAP_LIMITS.get(dof) or LEAP_LIMITS[joint]
        u.joint(dof, "revolute", parent, link, xyz=origin, rpy=jrpy,
                axis=clean(mat_vec(rt, axis)),
                limit=(lim[0], lim[1], LEAP_SERVO["effort"], LEAP_SERVO["velocity"]),
                damping=0.01)
        parent, parent_pos, parent_rot = link, pos, rot
    return segs


def leap_hand_toml(fingers):
    lo, hi = LEAP_PALM["lo"], LEAP_PALM["hi"]
    size = tuple(hi[i] - lo[i] for i in range(3))
    center = tuple((hi[i] + lo[i]) / 2 for i in range(3))
    out = [
        "# Hand description of leap-hand.urdf: named surface locations, no touch sensor",
        "# (the LEAP hand has no skin; force events read \"no data\" on it).",
        "# Segments are the servo-carrying links along each finger's line: the",
        "# sideways servo block (`<finger>_knuckle`) and the thumb's base blocks are",
        "# collision boxes only. See docs/hardware.md.",
        "# Generated by tools/gen_models.py; edit that script, not this file.",
        "",
        'urdf = "leap-hand.urdf"',
        "",
        "[[hands]]",
        'prefix = ""',
        'side = "right"',
        'wrist = { link = "palm", point = [%s, %s, %s], normal = [-1.0, 0.0, 0.0] }'
        % (f(lo[0]), f(center[1]), f(center[2])),
        'palm = { link = "palm", center = [%s, %s, %s], size = [%s, %s, %s], '
        'front = [0.0, 0.0, -1.0], radial = [0.0, 1.0, 0.0] }'
        % (f(center[0]), f(center[1]), f(center[2]), f(size[0]), f(size[1]), f(size[2])),
    ]
    for name, segs in fingers:
        out.append("")
        out.append("[[hands.fingers]]")
        out.append('name = "%s"' % name)
        out.append("front = [0.0, 0.0, -1.0]")
        out.append("radial = [0.0, 1.0, 0.0]")
        out.append("segments = [")
        for seg, link, length, r in segs:
            out.append('  { name = "%s", link = "%s", length = %s, radius = %s },'
                       % (seg, link, f(length), f(r)))
        out.append("]")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    right_hand()
    left_hand_arm()
    dual_arm()
    leap_hand()
    print("wrote models/ (right-hand, left-hand-arm, dual-arm, leap-hand)")
