"""The estimator apart from its file format: no import circle inside fathom.tphsmm, the model
file works on plain fitted parameters, and the shipped files plan exactly as they did."""

import ast
from pathlib import Path

import numpy as np
import pytest

import fathom.tphsmm
from fathom.synthetic import pose_reach
from fathom.tphsmm import TPHSMM, model_file
from fathom.tphsmm.params import FittedParams
from fathom.tphsmm.selection import StateCountSearch

PACKAGE = Path(fathom.tphsmm.__file__).parent
BEFORE = Path(__file__).parent / "data" / "plans_before_split.npz"


def _imports(path: Path) -> set[str]:
    """The fathom.tphsmm modules a module imports (at any depth of its code)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("fathom.tphsmm"):
            if node.module == "fathom.tphsmm":
                out |= {f"fathom.tphsmm.{a.name}" for a in node.names}
            else:
                out.add(node.module)
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("fathom.tphsmm.")}
    return out


def _find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state and (found := visit(n)):
            return found
    return None


def test_no_import_circle_in_the_package():
    graph = {f"fathom.tphsmm.{p.stem}": _imports(p) for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
    graph = {k: {m for m in v if m in graph and m != k} for k, v in graph.items()}
    assert len(graph) >= 15
    assert _find_cycle(graph) is None, f"import circle: {' -> '.join(_find_cycle(graph))}"
    assert "fathom.tphsmm.model" not in graph["fathom.tphsmm.model_file"]
    assert "fathom.tphsmm.model" not in graph["fathom.tphsmm.selection"]


def test_the_cycle_finder_finds_a_circle():
    assert _find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _find_cycle({"a": {"b"}, "b": set()}) is None


def test_the_file_holds_a_frozen_parameters_object(pose_model):
    params = model_file.decode(pose_model.to_bytes())
    assert isinstance(params, FittedParams)
    with pytest.raises(AttributeError):
        params.n_states = 3
    assert not params.means.flags.writeable
    np.testing.assert_array_equal(params.means, pose_model.means_)
    assert model_file.encode(params) == pose_model.to_bytes()
    again = TPHSMM.from_params(params)
    assert again == pose_model and again.get_params() == pose_model.get_params()


def test_state_count_search_leaves_the_estimator_alone():
    demos, frames, _ = pose_reach(5, 120, seed=2)
    base = TPHSMM(n_states=4, seed=0, max_iter=20)
    search = StateCountSearch(base, states_range=(2, 3)).fit(demos, frames)
    assert base.n_states == 4 and base._params is None  # never changed, never fitted
    assert search.n_states_ in (2, 3) and [k for k, _ in search.curve_] == [2, 3]
    assert search.best_estimator_.n_states == search.n_states_ == search.best_estimator_.n_states_
    auto = TPHSMM(n_states="auto", states_range=(2, 3), seed=0, max_iter=20).fit(demos, frames)
    assert auto.n_states == "auto" and auto.n_states_ == search.n_states_
    assert auto.n_states_curve_ == search.curve_


@pytest.mark.parametrize("version", ["v1", "v2", "v3"])
def test_model_files_plan_exactly_as_before_the_split(version):
    """Plans frozen from the code before the estimator / file / planner split (v1: the file once
    shipped as models/valve.tphsmm, its bytes kept here; v2, v3: files fitted then)."""
    ref = np.load(BEFORE)
    data = ref[version].tobytes()
    m = TPHSMM.from_bytes(data)
    assert m.model_id == str(ref[version + "_id"]) and m.to_bytes() == data
    demos, frames, _ = pose_reach(8, 200, seed=1)
    for i in (6, 7):
        p = m.reproduce(frames[i], demos[i][0], 150)
        np.testing.assert_allclose(p.x, ref[f"{version}_plan{i}_x"], rtol=0, atol=1e-9)
        np.testing.assert_array_equal(p.states, ref[f"{version}_plan{i}_states"])
        np.testing.assert_allclose(p.stiffness, ref[f"{version}_plan{i}_stiff"], rtol=1e-9, atol=1e-9)
        cont = m.planner(frames[i]).plan(demos[i][40], 100, observed=demos[i][:40]).x
        np.testing.assert_allclose(cont, ref[f"{version}_cont{i}"], rtol=0, atol=1e-9)
        np.testing.assert_allclose(m.map_state(demos[i][50], frames[i], frames[(i + 1) % 8]), ref[f"{version}_map{i}"], atol=1e-9)


def test_the_version_4_valve_model_plans_exactly_as_before_the_paths():
    """The version 4 file once shipped as models/valve.tphsmm (no states' paths, timed by the
    forward variable; its bytes are kept here), its plans frozen before the paths and the chain
    timing existed: the same bytes, id and plans."""
    ref = np.load(Path(__file__).parent / "data" / "plans_v4.npz")
    data = ref["v4"].tobytes()
    m = TPHSMM.from_bytes(data)
    assert m.model_id == str(ref["v4_id"]) and m.to_bytes() == data
    assert m.path_coefficients_ is None and m.timing_ == "forward"
    demos, frames, _ = pose_reach(8, 200, seed=1)
    for i in (6, 7):
        p = m.reproduce(frames[i], demos[i][0], 150, warn=False)
        np.testing.assert_allclose(p.x, ref[f"v4_plan{i}_x"], rtol=0, atol=1e-9)
        np.testing.assert_array_equal(p.states, ref[f"v4_plan{i}_states"])
        np.testing.assert_allclose(p.stiffness, ref[f"v4_plan{i}_stiff"], rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(m.reproduce(frames[i], demos[i][0]).x, ref[f"v4_default{i}"], rtol=0, atol=1e-9)
        cont = m.planner(frames[i]).plan(demos[i][40], 100, observed=demos[i][:40], warn=False).x
        np.testing.assert_allclose(cont, ref[f"v4_cont{i}"], rtol=0, atol=1e-9)
        np.testing.assert_allclose(m.map_state(demos[i][50], frames[i], frames[(i + 1) % 8]), ref[f"v4_map{i}"], atol=1e-9)
