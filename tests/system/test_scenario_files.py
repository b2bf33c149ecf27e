"""Scenario files: found in the project root ($FATHOM_HOME or the checkout), clear errors."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from fathom.scenario import ROOT, load_scenario


def test_every_shipped_scenario_loads_and_names_existing_files():
    for f in sorted((ROOT / "scenarios").glob("*.yaml")):
        sc = load_scenario(f.stem)
        assert sc.path(sc.model).is_file(), f
        assert sc.path(sc.link.profile).is_file(), f


def test_unknown_scenario_lists_the_known_ones():
    with pytest.raises(FileNotFoundError, match="known: .*mixed-geo"):
        load_scenario("no-such-scenario")


def test_fathom_home_points_at_another_project_root(tmp_path):
    home = tmp_path / "site"
    shutil.copytree(ROOT / "scenarios", home / "scenarios")
    (home / "scenarios" / "only-here.yaml").write_text((ROOT / "scenarios" / "mixed-geo.yaml").read_text())
    code = ("from fathom.scenario import ROOT, load_scenario; from fathom.scene import models_dir; "
            "print(ROOT); print(load_scenario('only-here').name); print(models_dir())")
    env = {**os.environ, "FATHOM_HOME": str(home)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout.split()
    assert out == [str(home.resolve()), "only-here", str(home.resolve() / "models")]
    # a root without scenarios/ says so, and how to fix it
    env["FATHOM_HOME"] = str(tmp_path / "empty")
    bad = subprocess.run([sys.executable, "-c", "from fathom.scenario import load_scenario; load_scenario('mixed-geo')"],
                         env=env, capture_output=True, text=True)
    assert bad.returncode != 0 and "set FATHOM_HOME" in bad.stderr
    assert Path(env["FATHOM_HOME"]).exists() is False  # nothing was created there
