"""Sweep specs: how cases are built (deterministic, grid order, valve moves), and clear errors."""

import numpy as np
import pytest

from fathom.orchestration.runner.sweep.spec import SweepSpec, is_spec, load_spec
from fathom.scenario import ROOT
from fathom.tphsmm import quaternion as quat


def spec(**kw):
    doc = dict(name="t", base="mixed-geo", cases=12, seed=5,
               parameters={"valve_offset_m": {"uniform": [0.0, 0.3]}, "valve_rotation_deg": {"grid": [0, 30, 60]},
                           "link_profile": {"choice": ["lab", "leo"]}, "operator_speed": {"uniform": [0.8, 1.2]}})
    doc.update(kw)
    return SweepSpec(**doc)


def test_a_case_is_a_function_of_the_spec_and_its_index_only():
    a, b = spec(), spec()
    forward = [a.case(i) for i in range(12)]
    backward = [b.case(i) for i in reversed(range(12))][::-1]
    for x, y in zip(forward, backward):
        assert x.model_dump() == y.model_dump()
    assert len({c.case_seed for c in forward}) == 12
    assert spec(seed=6).case(3).case_seed != forward[3].case_seed
    # the parameters reach the scenario
    c = forward[4]
    assert c.scenario.link.profile == f"netem/{c.params['link_profile']}.yaml"
    assert c.scenario.operator.speed == c.params["operator_speed"]
    assert 0.8 <= c.params["operator_speed"] <= 1.2
    assert c.run_seed == c.case_seed


def test_grid_points_in_mixed_radix_and_cases_default_to_the_grid():
    s = SweepSpec(name="g", base="cut-midway", parameters={"cut_at_fraction": {"grid": [0.2, 0.5]},
                                                            "link_profile": {"grid": ["lab", "geo-vsat", "leo"]}})
    assert s.cases == 6
    points = [(c.params["cut_at_fraction"], c.params["link_profile"]) for c in map(s.case, range(6))]
    assert points == [(0.2, "lab"), (0.2, "geo-vsat"), (0.2, "leo"), (0.5, "lab"), (0.5, "geo-vsat"), (0.5, "leo")]
    assert [s.case(i).scenario.link.cut_at_fraction for i in range(6)] == [0.2] * 3 + [0.5] * 3
    # more cases than grid points: the grid repeats, each repeat with its own seed
    s2 = s.model_copy(update={"cases": 12})
    assert s2.case(7).params == s2.case(1).params and s2.case(7).case_seed != s2.case(1).case_seed


def test_valve_moved_and_turned_by_exactly_the_drawn_amounts():
    s = spec()
    op = np.asarray(s.base_scenario().scene.operator_valve)
    for i in range(12):
        c = s.case(i)
        v = np.asarray(c.robot_valve)
        assert np.linalg.norm(v[:3] - op[:3]) == pytest.approx(c.params["valve_offset_m"], abs=1e-9)
        assert np.degrees(quat.angle_between(v[3:], op[3:])) == pytest.approx(c.params["valve_rotation_deg"], abs=1e-6)
        assert c.scenario.scene.robot_valve == pytest.approx(c.robot_valve)


def test_operator_seed_and_dotted_fields():
    s = SweepSpec(name="d", base="mixed-geo", cases=4,
                  parameters={"operator_seed": {"integers": [0, 3]}, "operator.hesitations": {"grid": [0, 2]},
                              "restore_policy": {"choice": ["finish_autonomous"]}},
                  overrides={"time_limit_s": 25.0})
    c = s.case(1)
    assert c.run_seed == c.params["operator_seed"] and 0 <= c.run_seed < 3
    assert c.scenario.operator.hesitations == 2 and c.scenario.engine.restore_policy == "finish_autonomous"
    assert c.scenario.time_limit_s == 25.0


@pytest.mark.parametrize("params, cases, message", [
    ({"valve_wobble": {"uniform": [0, 1]}}, 3, "unknown parameter 'valve_wobble'"),
    ({"valve_offset_m": {"uniform": [0.3, 0.1]}}, 3, "low <= high"),
    ({"operator_seed": {"integers": [4, 4]}}, 3, "low < high"),
    ({"valve_offset_m": {"uniform": [0, 1]}}, None, "give `cases`"),
    ({"valve_offset_m": {"between": [0, 1]}}, 3, "parameters.valve_offset_m"),
])
def test_bad_specs_say_what_is_wrong(params, cases, message):
    with pytest.raises(ValueError, match=message):
        SweepSpec(name="bad", base="mixed-geo", cases=cases, parameters=params)


def test_bad_values_and_fields_are_caught_when_the_spec_loads(tmp_path, write_spec):
    bad_value = write_spec("v", "base: cut-midway\ncases: 2\nparameters:\n  cut_at_fraction: {grid: [1.5]}\n")
    with pytest.raises(ValueError, match="cut_at_fraction"):
        load_spec(bad_value)
    bad_field = write_spec("f", "base: mixed-geo\ncases: 2\nparameters:\n  operator.wings: {grid: [1]}\n")
    with pytest.raises(ValueError, match="'operator.wings' is not a scenario field"):
        load_spec(bad_field)
    with pytest.raises(FileNotFoundError, match="sweep spec not found"):
        load_spec(tmp_path / "none.yaml")
    missing_base = write_spec("b", "base: no-such-scenario\ncases: 2\nparameters:\n  operator_speed: {grid: [1.0]}\n")
    with pytest.raises(FileNotFoundError, match="scenario not found"):
        load_spec(missing_base)


def test_codec_sets_the_scenarios_link_codec():
    s = SweepSpec(name="c", base="mixed-geo", cases=2, parameters={"codec": {"grid": ["raw", "predictive"]}})
    assert [s.case(i).scenario.link.codec for i in range(2)] == ["raw", "predictive"]
    bad = SweepSpec(name="c", base="mixed-geo", cases=1, parameters={"codec": {"choice": ["msgpack"]}})
    with pytest.raises(ValueError, match="codec"):
        bad.case(0)


def test_shipped_specs_load_and_are_sized_for_minutes():
    specs = sorted((ROOT / "sweeps").glob("*.yaml"))
    assert {p.stem for p in specs} >= {"valve-discrepancy", "cut-by-link"}
    for p in specs:
        assert is_spec(p)
        s = load_spec(p)
        assert 100 <= s.cases <= 250, p
    assert not is_spec(ROOT / "scenarios" / "mixed-geo.yaml")
