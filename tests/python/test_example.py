"""scripts/python_example.py, the example docs/python.md walks through, runs and writes its files."""

import os
import subprocess
import sys

from conftest import SOURCE


def test_the_example_script_runs(tmp_path):
    p = subprocess.run([sys.executable, str(SOURCE / "scripts" / "python_example.py"), str(tmp_path / "out")],
                       capture_output=True, text=True, env=os.environ, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "Table II stacking: 12 steps" in p.stdout and "plans without failure" in p.stdout
    assert "before_only keying" in p.stdout
    for f in ("scene.png", "demonstrations.png", "compare/table3.csv"):
        assert (tmp_path / "out" / f).is_file(), f
