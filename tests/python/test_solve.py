"""octamp.solve: the report of `octamp solve --json`, the database across calls, and the errors."""

import octamp
import pytest
from conftest import octamp_json

TIMES = {"wall_seconds", "plan_ms", "timings_ms"}


def without_times(value):
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if k not in TIMES and not k.endswith("_ms")}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def test_the_report_is_that_of_the_command_line():
    r = octamp.solve("stacking", seed=4)
    assert r.solved and r.mode == "ac" and r.demonstrations > 0
    assert all(a.outcome == "ok" for a in r.actions) and r.actions[0].key.startswith("- | pick-top")
    cli = octamp_json("solve", "--task", "stacking", "--seed", "4", "--json")
    assert without_times(r) == without_times(cli)


def test_a_database_file_carries_the_schemata_to_a_run_without_teacher(tmp_path):
    db = tmp_path / "schemata.sqlite"
    taught = octamp.solve("stacking", seed=2, db=db)
    assert taught.solved and taught.new_acs > 0
    replayed = octamp.solve("stacking", seed=2, db=db, teacher=False)
    assert replayed.solved and replayed.demonstrations == 0 and replayed.new_acs == 0


def test_errors_arrive_as_the_exit_codes_classes(tmp_path):
    with pytest.raises(octamp.MissingDemonstration) as e:
        octamp.solve("stacking", seed=2, teacher=False)
    assert e.value.exit_code == 6 and "teacher is off" in str(e.value)
    with pytest.raises(octamp.UsageError, match="nonsense.key"):
        octamp.solve("stacking", seed=2, settings={"nonsense.key": 1})
    with pytest.raises(octamp.UsageError, match="perturb"):
        octamp.solve("stacking", seed=2, perturb=["whiteb:push"])
    with pytest.raises(octamp.BadInput, match="nosuch"):
        octamp.solve("stacking", seed=2, perturb=["nosuch:move=0.02,0@t=1"])
    corrupt = tmp_path / "corrupt.sqlite"
    corrupt.write_bytes(b"this is no database" * 100)
    with pytest.raises(octamp.BadInput, match="corrupt.sqlite"):
        octamp.solve("stacking", seed=2, db=corrupt)
    assert corrupt.read_bytes() == b"this is no database" * 100  # nothing overwritten


def test_settings_and_disturbances_reach_the_loop():
    r = octamp.solve("stacking", seed=1, perturb=["whiteb:move=0.03,0:0.5@t=0.5"], settings={"loop.avoid_refused": False})
    assert len(r.disturbances) == 1 and r.disturbances[0].spec.startswith("whiteb:move")


def diverging_scenario(folder):
    """The stacking scene plus a hinge with a 1e9 N·m/rad spring released off its rest angle:
    explicit integration at 5 ms cannot keep it (as tests/sim/test_batch_faults.cpp)."""
    from conftest import SOURCE
    models = SOURCE / "models"
    (folder / "scenes").mkdir(parents=True)
    for part in ("common", "robot", "meshes", "objects"):
        (folder / part).symlink_to(models / part)
    scene = (models / "scenes" / "stacking.xml").read_text()
    lamp = ('    <body name="lamp" pos="1.2 1.2 0.3"><joint name="lamp" type="hinge" axis="0 0 1" limited="false" '
            'stiffness="1e9" springref="0.5"/><geom type="box" size="0.02 0.02 0.02" mass="0.01"/></body>\n  </worldbody>')
    (folder / "scenes" / "scene.xml").write_text(scene.replace("  </worldbody>", lamp, 1))
    spec = (SOURCE / "scenarios" / "stacking" / "scenario.yaml").read_text()
    spec = spec.replace("scene: models/scenes/stacking.xml", f"scene: {folder / 'scenes' / 'scene.xml'}", 1)
    (folder / "scenario.yaml").write_text(spec)
    return folder / "scenario.yaml"


def test_a_diverging_simulation_raises_simulation_diverged(tmp_path):
    scenario = diverging_scenario(tmp_path / "diverging")
    with pytest.raises(octamp.SimulationDiverged) as e:
        octamp.solve(scenario=scenario, seed=0)
    assert e.value.exit_code == 4 and "diverged" in str(e.value)
    with pytest.raises(octamp.SimulationDiverged):
        octamp.Scene(scenario=str(scenario), seed=0)
