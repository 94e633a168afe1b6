"""octamp.Scene: the settled scene of `octamp scene`, its poses and a rendered frame."""

import numpy
import octamp
import pytest
from conftest import octamp_json


def test_the_settled_facts_are_those_of_octamp_scene():
    s = octamp.Scene("pouring", seed=3)
    cli = octamp_json("scene", "--task", "pouring", "--seed", "3", "--json")
    assert s.facts == cli["observed"] and s.intended == cli["intended"] and s.matches == cli["matches"]
    assert s.task == "pouring" and s.seed == 3
    assert "(:init" in s.problem()


def test_poses_are_given_for_every_object_and_lie_above_the_table():
    s = octamp.Scene("stacking", seed=5)
    assert sorted(s.poses) == sorted(s.objects)
    for x, y, z, qw, qx, qy, qz in s.poses.values():
        assert 0.3 < z < 1.5
        assert abs(qw * qw + qx * qx + qy * qy + qz * qz - 1) < 1e-6


def test_render_gives_an_rgb_array_of_the_asked_size():
    s = octamp.Scene("stacking", seed=5)
    image = s.render(160, 120, shadows=False)
    assert isinstance(image, numpy.ndarray) and image.dtype == numpy.uint8 and image.shape == (120, 160, 3)
    assert image.std() > 5  # something was drawn: a uniform frame is no scene
    top = s.render(160, 120, camera="top", shadows=False)
    assert not numpy.array_equal(image, top)


def test_errors_name_the_cause(tmp_path):
    s = octamp.Scene("stacking", seed=0)
    with pytest.raises(octamp.UsageError, match="no camera 'nowhere'"):
        s.render(camera="nowhere")
    with pytest.raises(octamp.UsageError):
        octamp.Scene()
    with pytest.raises(octamp.BadInput, match="juggling"):
        octamp.Scene("juggling")
    bad = tmp_path / "scenario.yaml"
    bad.write_text("task: stacking\nobjects: [unclosed\n")
    with pytest.raises(octamp.BadInput, match="scenario.yaml"):
        octamp.Scene(scenario=str(bad))
