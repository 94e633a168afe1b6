#!/usr/bin/env python3
"""Writes the collision geoms of octamp's hollow containers into models/objects/<name>_geoms.xml.

MuJoCo collides a mesh by its convex hull, which would fill a cup, so each container is a ring of
box walls (a regular 12-gon), a square bottom plate and, for the bottle, a ring of tilted plates
forming a conical neck around a round mouth. Walls stop 3 mm above the body origin so an upright container stands on
its bottom plate alone (4 contacts, not 50). The body frame is the centre of the bottom, +z out of
the opening. MuJoCo refuses to include one file twice, so each named object gets its own file;
a scene wraps it as <body name=..><freejoint/><include file=../objects/NAME_geoms.xml/></body>.
Run from the repository root:  python3 scripts/gen_containers.py
"""
import math
import os

N_WALLS = 12
FLOOR = 0.006   # bottom plate thickness
LIFT = 0.003    # walls start this far above the body origin
NECK = 0.050    # height of the bottle's conical neck
# The neck narrows to a mouth whose outside (mouth radius + wall) is well inside a cup's opening:
# a cup turned upside down over the bottle then goes down over the neck, so the bottle's top is
# inside the cup (the pouring domain's (in cup bottle)), and the cup's wall stands clear of the
# bottle over the top centimetres of the neck, where a hand can take the cup off again


def geoms(name, outer_r, wall, height, mouth_r, density, rgba):
    half_t = wall / 2.0
    r_mid = outer_r - half_t
    half_len = outer_r * math.tan(math.pi / N_WALLS)
    top = height - (NECK if mouth_r is not None else 0.0)
    hz = (top - LIFT) / 2.0
    # the plate's corners stay inside the outer wall; the gaps it leaves at the wall are
    # narrower than a water bead
    plate = outer_r / math.sqrt(2.0) - 0.0005
    kind = "bottle" if mouth_r is not None else "cup"
    out = [f'<geom name="{name}_visual" class="visual" type="mesh" mesh="{kind}" rgba="{rgba}"/>',
           f'<geom name="{name}_bottom" class="object" group="3" type="box" size="{plate:.5f} {plate:.5f} {FLOOR / 2:.5f}" '
           f'pos="0 0 {FLOOR / 2:.5f}" density="{density}" rgba="{rgba}"/>']
    # the rim plate stands in for the ring of walls and shoulders wherever the container touches the
    # table or another object by its top; water passes through it (see defaults.xml)
    rim_t = 0.003
    # a bottle's plate spans its mouth only: wider, its corners would stand out of the neck
    rim = plate if mouth_r is None else (mouth_r + wall) / math.sqrt(2.0) - 0.0005
    out.append(f'<geom name="{name}_rim" class="container_rim" type="box" size="{rim:.5f} {rim:.5f} {rim_t / 2:.5f}" '
               f'pos="0 0 {height - rim_t / 2:.5f}" density="{density}"/>')
    for i in range(N_WALLS):
        a = 2.0 * math.pi * i / N_WALLS
        qw, qz = math.cos(a / 2.0), math.sin(a / 2.0)
        out.append(f'<geom name="{name}_wall{i}" class="container_wall" type="box" size="{half_t:.5f} {half_len:.5f} {hz:.5f}" '
                   f'pos="{r_mid * math.cos(a):.6f} {r_mid * math.sin(a):.6f} {LIFT + hz:.5f}" '
                   f'quat="{qw:.8f} 0 0 {qz:.8f}" density="{density}" rgba="{rgba}"/>')
    if mouth_r is not None:
        # a short conical neck from the wall (inner radius at NECK below the top) to the mouth:
        # tilted beyond about 100 degrees the neck slopes down to the lip and the water runs out
        r0, z0n = outer_r - wall, height - NECK
        r1, z1n = mouth_r, height
        length = math.hypot(r1 - r0, z1n - z0n)
        nr, nz = (z1n - z0n) / length, (r0 - r1) / length   # outward normal of the neck surface
        psi = math.atan2(r1 - r0, z1n - z0n)                 # tilt of the plate about its tangent
        rc = (r0 + r1) / 2.0 + half_t * nr
        zc = (z0n + z1n) / 2.0 + half_t * nz
        # the tilted plates' top corners would stand above the mouth, and a cup upside down on
        # the bottle would rest on them instead of on the rim plate: keep them half a millimetre under
        top_corner = zc + (length / 2.0) * math.cos(psi) + half_t * abs(math.sin(psi))
        zc -= max(0.0, top_corner - (height - 0.0005))
        neck_len = rc * math.tan(math.pi / N_WALLS) + 0.001
        for i in range(N_WALLS):
            a = 2.0 * math.pi * i / N_WALLS
            qyaw = (math.cos(a / 2.0), 0.0, 0.0, math.sin(a / 2.0))
            qtilt = (math.cos(psi / 2.0), 0.0, math.sin(psi / 2.0), 0.0)
            w1, x1, y1, z1 = qyaw
            w2, x2, y2, z2 = qtilt
            q = (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                 w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)
            out.append(f'<geom name="{name}_neck{i}" class="container_wall" type="box" '
                       f'size="{half_t:.5f} {neck_len:.5f} {length / 2.0:.5f}" '
                       f'pos="{rc * math.cos(a):.6f} {rc * math.sin(a):.6f} {zc:.5f}" '
                       f'quat="{q[0]:.8f} {q[1]:.8f} {q[2]:.8f} {q[3]:.8f}" density="{density}" rgba="{rgba}"/>')
    return out


OBJECTS = [
    # name, outer radius, wall, height, mouth radius (None: open top), density, colour
    ("bottle", 0.040, 0.005, 0.200, 0.020, 450, "0.55 0.8 0.6 0.6"),
    ("whiteC", 0.037, 0.005, 0.090, None, 600, "0.95 0.95 0.92 1"),
    ("redC", 0.037, 0.005, 0.090, None, 600, "0.85 0.12 0.1 1"),
]


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models", "objects")
    for name, r, w, h, mouth, dens, rgba in OBJECTS:
        kind = "bottle" if mouth is not None else "cup"
        with open(os.path.join(root, f"{name}_geoms.xml"), "w") as f:
            f.write(f"<!-- {name}: hollow {kind}, outer radius {r} m, wall {w} m, height {h} m"
                    + (f", mouth radius {mouth} m" if mouth else ", open top") + ".\n"
                    "     Generated by scripts/gen_containers.py; edit the script, not this file. -->\n")
            f.write("<mujoco>\n")
            for g in geoms(name, r, w, h, mouth, dens, rgba):
                f.write("  " + g + "\n")
            f.write("</mujoco>\n")



def water(path, count, radius, centre, floor_z):
    """Water beads on a square lattice inside the bottle standing at centre (x, y) on floor_z.

    A frictionless sphere never needs to turn, so each bead has three slide joints instead of a
    free joint: half the degrees of freedom, which the constraint solver's cost grows with."""
    spacing = 2.0 * radius + 0.0012
    cells = [(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1)]
    with open(path, "w") as f:
        f.write(f"<!-- {count} water beads of radius {radius} m (1000 kg/m^3) resting in the bottle at its\n"
                "     default place; octamp::sim::Water refills any container. Generated by\n"
                "     scripts/gen_containers.py. -->\n<mujoco>\n")
        for k in range(count):
            layer, cell = divmod(k, len(cells))
            i, j = cells[cell]
            x = centre[0] + i * spacing + (0.001 if layer % 2 else 0.0)
            y = centre[1] + j * spacing
            z = floor_z + FLOOR + radius + 0.0005 + layer * spacing
            f.write(f'  <body name="water{k}" pos="{x:.5f} {y:.5f} {z:.5f}">'
                    f'<joint name="water{k}_x" class="water" axis="1 0 0"/>'
                    f'<joint name="water{k}_y" class="water" axis="0 1 0"/>'
                    f'<joint name="water{k}_z" class="water" axis="0 0 1"/>'
                    f'<geom name="water{k}" class="water" size="{radius}"/></body>\n')
        f.write("</mujoco>\n")


if __name__ == "__main__":
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models", "objects")
    main()
    # water.xml starts from this lattice; experiments/sim_bench/settle_water then settles it
    if not os.path.exists(os.path.join(root, "water.xml")):
        water(os.path.join(root, "water.xml"), 30, 0.0065, (0.55, 0.18), 0.70)
