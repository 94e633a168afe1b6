"""octamp.plan: the planner of `octamp plan`, its results and its errors."""

import octamp
import pytest
from conftest import SCENARIOS, octamp_json

STACKING = SCENARIOS / "stacking" / "domain.pddl"
TABLE2 = SCENARIOS / "stacking" / "problems" / "table2.pddl"

TINY_DOMAIN = """(define (domain tiny) (:requirements :strips)
  (:predicates (a) (b))
  (:action make-b :parameters () :precondition (a) :effect (b)))
"""


def test_plans_table2_as_the_command_line_does():
    r = octamp.plan(STACKING, TABLE2)
    assert r.status == "solved"
    assert r.length == 12 and r.cost == 12 and len(r.plan) == 12
    assert r.plan[0].startswith("(pick-top")
    assert r.expanded > 0 and set(r.time_s) == {"parse", "ground", "search", "total"}
    cli = octamp_json("plan", "--domain", STACKING, "--problem", TABLE2, "--json")
    assert r.plan == cli["plan"] and r.expanded == cli["expanded"] and r.heuristic == cli["heuristic"]


def test_search_and_heuristic_are_chosen_by_name():
    r = octamp.plan(STACKING, TABLE2, search="gbfs")
    assert r.search == "gbfs" and r.heuristic == "ff"
    assert octamp.plan(STACKING, TABLE2, heuristic="lmcut").heuristic == "lmcut"
    with pytest.raises(octamp.UsageError) as e:
        octamp.plan(STACKING, TABLE2, search="dijkstra")
    assert e.value.exit_code == 2 and "search" in str(e.value)


def test_an_unsolvable_problem_raises_no_plan(tmp_path):
    (tmp_path / "d.pddl").write_text(TINY_DOMAIN)
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain tiny) (:init) (:goal (b)))\n")
    with pytest.raises(octamp.NoPlan) as e:
        octamp.plan(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert e.value.exit_code == 12 and "no plan exists" in str(e.value)


def test_a_malformed_file_names_file_and_line(tmp_path):
    (tmp_path / "d.pddl").write_text(TINY_DOMAIN)
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain tiny)\n (:init (a))\n (:goal (b))\n")
    with pytest.raises(octamp.BadInput) as e:
        octamp.plan(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert e.value.exit_code == 31 and "p.pddl:" in str(e.value)
    with pytest.raises(octamp.BadInput):
        octamp.plan(tmp_path / "missing.pddl", tmp_path / "p.pddl")


def test_a_limit_raises_limit_reached():
    with pytest.raises(octamp.LimitReached) as e:
        octamp.plan(STACKING, TABLE2, heuristic="blind", max_expansions=3)
    assert e.value.exit_code == 23 and "limit" in str(e.value)


def test_every_function_is_documented():
    for f in (octamp.plan, octamp.solve, octamp.run, octamp.compare, octamp.cli, octamp.load_batch, octamp.Scene,
              octamp.Scene.render, octamp.KeyStep.abstract):
        assert f.__doc__ and len(f.__doc__) > 30, f
