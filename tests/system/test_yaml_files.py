"""The three kinds of YAML file (config, scenario, link profile) say what is wrong with a bad
file, the same way, through one reader."""

import pytest

from fathom.config import load_settings
from fathom.scenario import load_scenario
from fathom.services.link.profile import ProfileError, load_profile
from fathom.services.link.service import LinkSettings
from fathom.yamlio import read_mapping

BAD = {"broken.yaml": "a: [1, 2\n", "list.yaml": "- 1\n- 2\n", "empty.yaml": ""}


@pytest.fixture
def files(tmp_path):
    for name, text in BAD.items():
        (tmp_path / name).write_text(text)
    return tmp_path


def test_read_mapping_names_the_file_and_the_problem(files):
    with pytest.raises(ValueError, match=r"widget .*broken\.yaml is not valid YAML"):
        read_mapping(files / "broken.yaml", "widget")
    with pytest.raises(ValueError, match=r"widget .*list\.yaml: expected a mapping"):
        read_mapping(files / "list.yaml", "widget")
    with pytest.raises(ValueError, match="expected a mapping"):
        read_mapping(files / "empty.yaml", "widget")
    assert read_mapping(files / "empty.yaml", "widget", empty_ok=True) == {}
    with pytest.raises(FileNotFoundError):
        read_mapping(files / "missing.yaml", "widget")
    (files / "ok.yaml").write_text("name: x\nrate: 2.5\nkeys: [a, b]\n")
    assert read_mapping(files / "ok.yaml", "widget") == {"name": "x", "rate": 2.5, "keys": ["a", "b"]}


@pytest.mark.parametrize("name, problem", [("broken.yaml", "is not valid YAML"), ("list.yaml", "expected a mapping")])
def test_each_loader_reports_a_bad_file_without_a_traceback_from_yaml(files, name, problem):
    with pytest.raises(ValueError, match=f"scenario .*{problem}"):
        load_scenario(files / name)
    with pytest.raises(ProfileError, match=f"link profile .*{problem}"):
        load_profile(files / name)
    with pytest.raises(ValueError, match=f"config file .*{problem}"):
        load_settings(LinkSettings, files / name)


def test_missing_and_empty_files(files):
    with pytest.raises(ProfileError, match="link profile not found"):
        load_profile(files / "missing.yaml")
    with pytest.raises(ValueError, match="config file not found"):
        load_settings(LinkSettings, files / "missing.yaml")
    assert load_settings(LinkSettings, files / "empty.yaml").profile == LinkSettings().profile  # an empty config: defaults
    with pytest.raises(ValueError, match="expected a mapping"):
        load_scenario(files / "empty.yaml")
