"""octamp.run / compare / cli and load_batch: batch folders and their tables in Python."""

import octamp
import pytest


def test_a_run_folder_is_read_into_tables():
    folder = octamp.run("stacking", runs=2, problems=2, seed=3, out="batch", echo=False)
    b = octamp.load_batch(folder)
    assert isinstance(b, octamp.Batch) and b.task == "stacking" and b.mode == "ac"
    assert len(b.problems) == 4 and {p["run"] for p in b.problems} == {0, 1}
    assert all(isinstance(p["seed"], int) and p["solved"] == 1 for p in b.problems)
    assert b.summary is not None and b.config["runs"] == 2
    assert len(b.actions) == sum(p["actions"] for p in b.problems)


def test_a_comparison_folder_holds_both_modes_and_table3():
    folder = octamp.compare("stacking", problems=2, seed=3, out="cmp", echo=False)
    c = octamp.load_batch(folder)
    assert isinstance(c, octamp.Comparison) and sorted(c.batches) == ["ac", "sa"]
    assert {r["mode"] for r in c.table3 if r["source"] == "octamp"} == {"sa", "ac"}
    assert c["sa"].problems[0]["seed"] == c["ac"].problems[0]["seed"]


def test_report_writes_the_page_of_a_folder():
    folder = octamp.run("stacking", runs=1, problems=2, seed=3, out="rep", echo=False)
    page = octamp.report(folder, echo=False)
    assert page == folder / "report" / "index.html" and "No action failed." in page.read_text()
    with pytest.raises(octamp.UsageError, match="neither a batch folder"):
        octamp.report(folder / "runs", echo=False)


def test_a_resumed_run_refuses_a_changed_batch_and_an_existing_folder():
    octamp.run("stacking", runs=1, problems=1, seed=3, out="b", echo=False)
    with pytest.raises(octamp.UsageError, match="not empty|--resume"):
        octamp.run("stacking", runs=1, problems=1, seed=3, out="b", echo=False)
    with pytest.raises(octamp.UsageError):
        octamp.run("stacking", runs=1, problems=1, seed=4, out="b", resume=True, echo=False)


def test_other_commands_run_through_cli():
    out = octamp.cli("states", "--task", "stacking", "--seed", "2", echo=False)
    assert "(:init" in out
    with pytest.raises(octamp.UsageError):
        octamp.cli("no-such-command", echo=False)


def test_bad_folders_and_tables_are_bad_input(tmp_path):
    with pytest.raises(octamp.BadInput, match="no such folder"):
        octamp.load_batch(tmp_path / "nothing")
    (tmp_path / "empty").mkdir()
    with pytest.raises(octamp.BadInput, match="neither a batch folder"):
        octamp.load_batch(tmp_path / "empty")
    folder = octamp.run("stacking", runs=1, problems=1, seed=3, out="x", echo=False)
    with open(folder / "problems.csv", "a") as f:
        f.write("1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23\n")
    with pytest.raises(octamp.BadInput, match=r"problems.csv:3"):
        octamp.load_batch(folder)


def test_frame_needs_pandas_only_when_asked():
    b = octamp.load_batch(octamp.run("stacking", runs=1, problems=1, seed=3, out="f", echo=False))
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            b.frame("problems")
    else:
        assert len(b.frame("problems")) == 1
