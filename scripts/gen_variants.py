#!/usr/bin/env python3
"""Writes octamp's scene variants: a scene per variant, models/scenes/<name>.xml (beside the
task scenes: the shared meshes are named relative to that folder), and its
scenario under scenarios/variants/<name>/ (scenario.yaml and, where the objects change, the
reference problem its initial states are reached from). Everything else (domain, goal,
teacher skills) is the base task's. Run from the repository root:
    python3 scripts/gen_variants.py
"""
import importlib.util
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOX = 0.025          # the paper's boxes: 5 cm cubes of 0.1 kg
BOX_MASS = 0.1
COLOURS = {"whiteB": "0.95 0.95 0.95 1", "blueB": "0.15 0.3 0.9 1", "greenB": "0.15 0.75 0.25 1",
           "redB": "0.85 0.15 0.15 1"}
PARTS_Y = [0.18, 0.0, -0.18, 0.0]  # the default pose of each box: one per part, a fourth on top

# name -> the boxes' half sizes (m), in scene order
STACKING = {
    "stacking-boxes-x0.8": {"whiteB": BOX * 0.8, "blueB": BOX * 0.8, "greenB": BOX * 0.8},
    "stacking-boxes-x1.25": {"whiteB": BOX * 1.25, "blueB": BOX * 1.25, "greenB": BOX * 1.25},
    "stacking-four-boxes": {"whiteB": BOX, "blueB": BOX, "greenB": BOX, "redB": BOX},
    "stacking-unequal-boxes": {"whiteB": BOX * 0.8, "blueB": BOX, "greenB": BOX * 1.25},
}


def stacking_scene(name, boxes):
    lines = [f"<!-- octamp variant {name}, written by scripts/gen_variants.py (edit the script, not this",
             "     file): the stacking scene with these boxes (half sizes in m, mass at the paper's density):",
             "     " + ", ".join(f"{b} {h:.4f}" for b, h in boxes.items()) + ". -->",
             f'<mujoco model="octamp_{name.replace("-", "_").replace(".", "_")}">',
             '  <compiler angle="radian" autolimits="true"/>',
             '  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="30" tolerance="1e-8"',
             '          cone="elliptic" impratio="5"/>',
             '  <size nconmax="200" njmax="800"/>',
             '  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/>',
             '    <headlight ambient="0.15 0.15 0.15" diffuse="0.12 0.12 0.12" specular="0.05 0.05 0.05"/></visual>',
             '  <include file="../common/defaults.xml"/>',
             '  <include file="../common/assets.xml"/>',
             '  <worldbody>',
             '    <include file="../common/world.xml"/>',
             '    <include file="../common/table.xml"/>',
             '    <include file="../robot/lwr4_arm.xml"/>']
    for i, (b, h) in enumerate(boxes.items()):
        z = 0.7 + h + 0.0001 + (2 * BOX * 1.3 if i == 3 else 0.0)
        mass = BOX_MASS * (h / BOX) ** 3
        lines += [f'    <body name="{b}" pos="0.55 {PARTS_Y[i]} {z:.4f}">',
                  f'      <freejoint name="{b}"/>',
                  f'      <geom name="{b}" class="object" type="box" size="{h:.5f} {h:.5f} {h:.5f}" mass="{mass:.4f}" '
                  f'rgba="{COLOURS[b]}"/>',
                  '    </body>']
    lines += ['  </worldbody>', '  <include file="../robot/lwr4_actuators.xml"/>',
              '  <include file="../robot/lwr4_self_contact.xml"/>', '</mujoco>', '']
    return "\n".join(lines)


def stacking_scenario(name, boxes):
    base = open(os.path.join(ROOT, "scenarios/stacking/scenario.yaml")).read()
    body = base[base.index("table_parts:"):]
    objects = "objects:\n" + "".join(f"  - {{name: {b.lower()}, type: box, body: {b}}}\n" for b in boxes)
    body = body[:body.index("objects:")] + objects + body[body.index("relations:"):]
    reference = "scenarios/stacking/problems/table2.pddl"
    if len(boxes) != 3:
        reference = f"scenarios/variants/{name}/reference.pddl"
    # the paper's 60 states keep their order file; other counts are sorted
    if len(boxes) != 3:
        body = "\n".join(l for l in body.split("\n") if not l.strip().startswith("order:"))
    body = body.replace("reachable_from: scenarios/stacking/problems/table2.pddl", f"reachable_from: {reference}")
    body = body.replace("# hand empty: 60 states", "# hand empty")
    head = (f"# Variant {name} of the stacking task, written by scripts/gen_variants.py (edit the script).\n"
            f"# Format: scenarios/README.md. Paths are relative to the repository root.\n"
            f"task: stacking\nscene: models/scenes/{name}.xml\n"
            f"domain: scenarios/stacking/domain.pddl\ngoal: scenarios/stacking/goal.pddl\n")
    return head + body


def four_box_reference():
    return """; The reference state of the four-box variant: the paper's Table II tower on tablem with the
; fourth box alone on tablel. Written by scripts/gen_variants.py.
(define (problem stacking-four-boxes-reference)
  (:domain stacking)
  (:objects whiteb blueb greenb redb - box
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tabler air)
         (on tablel redb) (under redb tablel) (on redb air)
         (on tablem greenb) (under greenb tablem)
         (on greenb blueb) (under blueb greenb)
         (on blueb whiteb) (under whiteb blueb)
         (on whiteb air))
  (:goal (in hand air)))
"""


# pouring: name -> (cup scale (radius and height), bottle height scale); walls and floors keep
# their thickness
POURING = {
    "pouring-cups-x0.85": (0.85, 1.0),
    "pouring-cups-x1.15": (1.15, 1.0),
    "pouring-bottle-x0.9": (1.0, 0.9),
    "pouring-bottle-x1.1": (1.0, 1.1),
}


# pouring scenes with the paper's objects in a changed world: name -> (friction factor, m
# each table part is narrower)
POURING_WORLDS = {
    "pouring-friction-x0.7": (0.7, 0.0),
    "pouring-parts-4cm-narrower": (1.0, 0.04),
}


def scaled_friction(k):
    """defaults.xml with every sliding friction coefficient (objects, table, pads) times k."""
    import re
    text = open(os.path.join(ROOT, "models/common/defaults.xml")).read()
    def scale(m):
        first, rest = m.group(1), m.group(2)
        return f'friction="{float(first) * k:.3g}{rest}"'
    text = re.sub(r'friction="([0-9.]+)( [^"]*)"', scale, text)
    return text.replace("<!-- Shared physics defaults of every octamp scene.",
                        f"<!-- Written by scripts/gen_variants.py: defaults.xml with every sliding friction x{k}.\n"
                        "     Shared physics defaults of every octamp scene.", 1)


def narrower_table(by):
    """table.xml with each part `by` m narrower (y), the parts still side by side on the frame."""
    import re
    text = open(os.path.join(ROOT, "models/common/table.xml")).read()
    half = 0.09 - by / 2.0
    text = text.replace('size="0.15 0.09 0.02"', f'size="0.15 {half:.3f} 0.02"')
    text = text.replace('<body name="tablel" pos="0.55 0.18 0.68">', f'<body name="tablel" pos="0.55 {2 * half:.3f} 0.68">')
    text = text.replace('<body name="tabler" pos="0.55 -0.18 0.68">', f'<body name="tabler" pos="0.55 {-2 * half:.3f} 0.68">')
    text = re.sub(r'pos="0.55 0.09 0.7003"', f'pos="0.55 {half:.3f} 0.7003"', text)
    text = re.sub(r'pos="0.55 -0.09 0.7003"', f'pos="0.55 {-half:.3f} 0.7003"', text)
    return text.replace("<!-- The work table,", f"<!-- Written by scripts/gen_variants.py: table.xml with each part {by * 100:.0f} cm narrower.\n     The work table,", 1)


def containers():
    spec = importlib.util.spec_from_file_location("gen_containers", os.path.join(ROOT, "scripts/gen_containers.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def pouring_scene(name, cup_k, bottle_k):
    gc = containers()
    base = open(os.path.join(ROOT, "models/scenes/pouring.xml")).read()
    dims = {o[0]: o for o in gc.OBJECTS}
    bottle_h = dims["bottle"][3] * bottle_k
    head = (f"<!-- octamp variant {name}, written by scripts/gen_variants.py (edit the script, not this\n"
            f"     file): the pouring scene with the cups' radius and height x{cup_k} and the bottle's height\n"
            f"     x{bottle_k} (walls, floors, the bottle's neck and mouth as the paper's). -->\n")
    text = head + base[base.index("<mujoco"):]
    text = text.replace('<mujoco model="octamp_pouring">', f'<mujoco model="octamp_{name.replace("-", "_").replace(".", "_")}">')
    meshes = (f'  <asset>\n    <mesh name="cup_{name}" file="../meshes/cup.stl" scale="{cup_k} {cup_k} {cup_k}"/>\n'
              f'    <mesh name="bottle_{name}" file="../meshes/bottle.stl" scale="1 1 {bottle_k}"/>\n  </asset>\n')
    text = text.replace('  <include file="../common/assets.xml"/>\n', '  <include file="../common/assets.xml"/>\n' + meshes)
    for obj in ("bottle", "whiteC", "redC"):
        n, r, w, h, mouth, dens, rgba = dims[obj]
        if obj == "bottle":
            h = bottle_h
        else:
            r, h = r * cup_k, h * cup_k
        kind = "bottle" if mouth is not None else "cup"
        geoms = [g.replace(f'mesh="{kind}"', f'mesh="{kind}_{name}"') for g in gc.geoms(n, r, w, h, mouth, dens, rgba)]
        text = text.replace(f'      <include file="../objects/{obj}_geoms.xml"/>\n', "".join("      " + g + "\n" for g in geoms))
    # the red cup's default pose covers the bottle: its floor on the mouth
    text = text.replace('<body name="redC" pos="0.55 0.18 0.9062"', f'<body name="redC" pos="0.55 0.18 {0.7001 + bottle_h + gc.FLOOR:.4f}"')
    return text


def pouring_scenario(name):
    base = open(os.path.join(ROOT, "scenarios/pouring/scenario.yaml")).read()
    body = base[base.index("domain:"):]
    head = (f"# Variant {name} of the pouring task, written by scripts/gen_variants.py (edit the script).\n"
            f"# Format: scenarios/README.md. Paths are relative to the repository root.\n"
            f"task: pouring\nscene: models/scenes/{name}.xml\n")
    return head + body


def pouring_world_scene(name, friction, narrower):
    defaults = "defaults.xml" if friction == 1.0 else f"defaults-friction-x{friction}.xml"
    table = "table.xml" if narrower == 0.0 else f"table-parts-{narrower * 100:.0f}cm-narrower.xml"
    base = open(os.path.join(ROOT, "models/scenes/pouring.xml")).read()
    head = (f"<!-- octamp variant {name}, written by scripts/gen_variants.py (edit the script, not this\n"
            f"     file): the pouring scene with {defaults} and {table} from models/common/. -->\n")
    text = head + base[base.index("<mujoco"):]
    text = text.replace('<mujoco model="octamp_pouring">', f'<mujoco model="octamp_{name.replace("-", "_").replace(".", "_")}">')
    text = text.replace('<include file="../common/defaults.xml"/>', f'<include file="../common/{defaults}"/>')
    text = text.replace('<include file="../common/table.xml"/>', f'<include file="../common/{table}"/>')
    if narrower > 0.0:  # the default poses on the outer parts move with them
        y = 0.18 - narrower
        text = text.replace("0.55 0.18 ", f"0.55 {y:.3f} ").replace("0.55 -0.18 ", f"0.55 {-y:.3f} ")
    return text


def third_cup_scene(name):
    gc = containers()
    base = open(os.path.join(ROOT, "models/scenes/pouring.xml")).read()
    head = (f"<!-- octamp variant {name}, written by scripts/gen_variants.py (edit the script, not this\n"
            f"     file): the pouring scene with a third cup, blueC, the size of the other two, on tablem. -->\n")
    text = head + base[base.index("<mujoco"):]
    text = text.replace('<mujoco model="octamp_pouring">', f'<mujoco model="octamp_{name.replace("-", "_")}">')
    _, r, w, h, mouth, dens, _ = {o[0]: o for o in gc.OBJECTS}["whiteC"]
    geoms = gc.geoms("blueC", r, w, h, mouth, dens, "0.2 0.35 0.85 1")
    body = ('    <body name="blueC" pos="0.55 0 0.7001">\n      <freejoint name="blueC"/>\n'
            + "".join("      " + g + "\n" for g in geoms) + "    </body>\n")
    return text.replace('    <include file="../objects/water.xml"/>\n', body + '    <include file="../objects/water.xml"/>\n')


def third_cup_scenario(name):
    text = pouring_scenario(name)
    text = text.replace("  - {name: redc,   type: cup, body: redC,   holds_objects: true}\n",
                        "  - {name: redc,   type: cup, body: redC,   holds_objects: true}\n"
                        "  - {name: bluec,  type: cup, body: blueC,  holds_objects: true}\n")
    text = "\n".join(l for l in text.split("\n") if not l.strip().startswith("order:"))
    text = text.replace("reachable_from: scenarios/pouring/problems/table2.pddl",
                        f"reachable_from: scenarios/variants/{name}/reference.pddl")
    return text.replace("nothing poured yet: 60 states", "nothing poured yet")


THIRD_CUP_REFERENCE = """; The reference state of the third-cup variant: the paper's Table II pouring state with the
; third cup upright on tablel. Written by scripts/gen_variants.py.
(define (problem pouring-third-cup-reference)
  (:domain pouring)
  (:objects bottle - bottle
            whitec redc bluec - cup
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tablel bluec) (under bluec tablel) (on bluec air) (side bluec air)
         (on tabler bottle) (under bottle tabler) (side bottle air) (in bottle water)
         (on bottle redc) (on redc bottle) (in redc bottle) (under redc air) (side redc air)
         (on tablem whitec) (on whitec tablem) (under whitec air) (side whitec air))
  (:goal (in hand air)))
"""


def write(rel, text):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_variant(name, scene, scenario, reference=None):
    """The variant's scene, its scenario and, when its objects differ, its reference problem."""
    write(f"models/scenes/{name}.xml", scene)
    write(f"scenarios/variants/{name}/scenario.yaml", scenario)
    if reference is not None:
        write(f"scenarios/variants/{name}/reference.pddl", reference)


def main():
    for name, boxes in STACKING.items():
        write_variant(name, stacking_scene(name, boxes), stacking_scenario(name, boxes),
                      four_box_reference() if len(boxes) == 4 else None)
    for name, (cup_k, bottle_k) in POURING.items():
        write_variant(name, pouring_scene(name, cup_k, bottle_k), pouring_scenario(name))
    for name, (friction, narrower) in POURING_WORLDS.items():
        if friction != 1.0:
            write(f"models/common/defaults-friction-x{friction}.xml", scaled_friction(friction))
        if narrower > 0.0:
            write(f"models/common/table-parts-{narrower * 100:.0f}cm-narrower.xml", narrower_table(narrower))
        write_variant(name, pouring_world_scene(name, friction, narrower), pouring_scenario(name))
    name = "pouring-third-cup"
    write_variant(name, third_cup_scene(name), third_cup_scenario(name), THIRD_CUP_REFERENCE)


if __name__ == "__main__":
    main()
