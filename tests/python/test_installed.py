"""The package installed into a prefix outside the tree is imported and reads the prefix's data."""

import os
import subprocess
import sys

from conftest import BUILD


def test_the_installed_package_imports_from_a_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ["OCTAMP_CMAKE"], "--install", str(BUILD), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    assert (site / "octamp" / "__init__.py").is_file() and not (site / "octamp" / "__init__.py").is_symlink()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OCTAMP_DATA_DIR")}
    env["PYTHONPATH"] = str(site)
    code = ("import octamp, sys; d = octamp.data_dir()[0]; print(octamp.__file__); print(d);"
            "r = octamp.plan(d + '/scenarios/stacking/domain.pddl', d + '/scenarios/stacking/problems/table2.pddl');"
            "print(r.length); print(octamp.Scene('stacking', seed=1).matches)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert p.returncode == 0, p.stderr
    module, data, length, matches = p.stdout.split()
    assert module.startswith(str(site)) and data == str(prefix / "share" / "octamp")
    assert length == "12" and matches == "True"
