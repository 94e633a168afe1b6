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
