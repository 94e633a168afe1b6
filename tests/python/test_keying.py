"""A keying written in Python: re-implementing SA gives the built-in SA's numbers."""

import csv

import octamp
import pytest

TIMING = {"plan_ms", "sim_s", "wall_s", "query_ms", "traversal_ms", "trajectory_ms"}


def py_sa(step):
    """The single-action baseline: the action alone, box colours dropped as the built-in does."""
    return step.abstract(step.action)


def py_ac(step):
    """The paper's action contexts: the neighbouring actions too."""
    return (step.abstract(step.previous), step.abstract(step.action), step.abstract(step.next))


def rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k not in TIMING} for r in csv.DictReader(f)]


def test_python_sa_reproduces_the_built_in_sa_on_a_sequence():
    built_in = octamp.run("stacking", runs=1, problems=6, seed=7, mode="sa", out="sa", jobs=1, echo=False)
    hooked = octamp.run("stacking", runs=1, problems=6, seed=7, keying=py_sa, out="py-sa", echo=False)
    assert octamp.load_batch(hooked).mode == "py_sa"
    a, b = rows(built_in / "problems.csv"), rows(hooked / "problems.csv")
    assert len(a) == 6 and a == b
    keys_a = [(r["action"], r["key"], r["demonstrated"], r["outcome"]) for r in rows(built_in / "actions.csv")]
    keys_b = [(r["action"], r["key"], r["demonstrated"], r["outcome"]) for r in rows(hooked / "actions.csv")]
    assert keys_a == keys_b and any(k.startswith("* | ") for _, k, _, _ in keys_a)


def test_python_ac_gives_the_built_in_keys():
    built_in = octamp.solve("stacking", seed=3)
    hooked = octamp.solve("stacking", seed=3, keying=py_ac)
    assert hooked.mode == "py_ac"
    assert [a.key for a in hooked.actions] == [a.key for a in built_in.actions]
    assert hooked.demonstrations == built_in.demonstrations


def test_the_hook_sees_the_plan_step():
    seen = []

    def watch(step):
        seen.append((step.t, step.action, step.previous, step.next, len(step.plan)))
        return step.abstract(step.action)

    octamp.solve("stacking", seed=3, keying=watch)
    t, action, previous, nxt, length = seen[0]
    assert t == 0 and previous == "" and action.startswith("pick-top") and nxt.startswith("place-top") and length >= 2


def test_a_failing_hook_raises_its_own_error_and_a_bad_key_a_type_error():
    def broken(step):
        raise RuntimeError("my keying broke")

    with pytest.raises(RuntimeError, match="my keying broke"):
        octamp.solve("stacking", seed=3, keying=broken)
    with pytest.raises(TypeError, match="returns a str"):
        octamp.solve("stacking", seed=3, keying=lambda step: 42, mode="numbers")
    with pytest.raises(ValueError, match="keying's key"):
        octamp.solve("stacking", seed=3, keying=lambda step: "(unbalanced", mode="unbalanced")
    with pytest.raises(octamp.UsageError, match="mode name of its own"):
        octamp.solve("stacking", seed=3, keying=py_sa, mode="sa")
    with pytest.raises(octamp.UsageError, match="mode name of its own"):
        octamp.solve("stacking", seed=3, keying=py_sa, mode="ac-operators")


def py_operators(step):
    """Neighbours by their operator only, as the built-in ac-operators keys them."""
    op = lambda a: a.split()[0] if a else ""
    return (op(step.previous), step.abstract(step.action), op(step.next))


def test_a_comparison_runs_built_in_keyings_beside_a_hook_on_the_same_problems():
    assert "ac-operators" in octamp.keyings() and "sa-layout" in octamp.keyings()
    out = octamp.compare("stacking", modes=["ac-operators", "py_operators"], problems=3, seed=7, keying=py_operators,
                         out="cmp-ops", echo=False)
    c = octamp.load_batch(out)
    assert set(c.batches) == {"ac-operators", "py_operators"}
    assert [r["mode"] for r in c.table3 if r["source"] == "octamp"] == ["ac-operators", "py_operators"]
    # the hook re-implements the built-in keying: the same keys, demonstrations and outcomes
    built_in, hooked = rows(out / "ac-operators" / "actions.csv"), rows(out / "py_operators" / "actions.csv")
    assert built_in == hooked and any(r["key"].startswith("pick-top | ") for r in built_in)


def test_the_hook_sees_the_facts_the_step_begins_with():
    seen = []

    def watch(step):
        seen.append(list(step.facts))
        return step.abstract(step.action)

    octamp.solve("stacking", seed=3, keying=watch)
    assert "(in hand air)" in seen[0] and any(f.startswith("(on table") for f in seen[0])
