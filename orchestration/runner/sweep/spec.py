"""Sweep specs (``sweeps/*.yaml``): a base scenario, the parameters to vary, a case count, a seed.

Case ``i`` of a spec is a pure function of the spec and ``i``: its seed is drawn from
``SeedSequence([spec.seed, i])``, its random draws come from a generator on that seed, and its
grid point is ``i`` in mixed radix over the grid parameters (the last one fastest). So a case's
scenario, and with ``fathom sim`` on a virtual clock its result, do not depend on which worker
ran it, how many there were, or in what order.

Parameters (each ``{grid: [...]}``, ``{choice: [...]}``, ``{uniform: [lo, hi]}`` or
``{integers: [lo, hi]}``, ``hi`` exclusive for integers):

- ``link_profile``: a file under ``netem/`` by name (``geo-vsat``) or a path
- ``valve_offset_m``, ``valve_rotation_deg``: the robot's valve is the operator's valve moved by
  this distance in a direction, and turned by this angle about an axis, both drawn from the
  case's seed (the eval's discrepancy cases do the same); when either is varied the other
  defaults to 0, and the base scenario's own ``robot_valve`` is not used
- ``cut_at_fraction``: the link cut for good at this fraction of the operator's task
- ``operator_seed``: the seed of the run (operator, perception noise, link); without it each
  case runs with its own case seed
- ``operator_speed``: the operator's pace; ``restore_policy``: the engine's policy on restore
- ``codec``: the operator stream's coding, the scenario's ``link.codec`` (raw, deadband, predictive)
- any scenario field, dotted: ``operator.hesitations``, ``scene.perception_noise_m``, ``model``
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Annotated, Any, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from fathom.scenario import ROOT, Scenario, load_scenario
from fathom.yamlio import read_mapping

MAX_CASES = 1_000_000


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Grid(_Strict):
    grid: list[float | int | str | bool] = Field(min_length=1, max_length=10_000)

    def values(self):
        return self.grid


class Choice(_Strict):
    choice: list[float | int | str | bool] = Field(min_length=1, max_length=10_000)

    def draw(self, rng: np.random.Generator):
        return self.choice[int(rng.integers(len(self.choice)))]


class Uniform(_Strict):
    uniform: tuple[float, float]

    @model_validator(mode="after")
    def _ordered(self):
        lo, hi = self.uniform
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise ValueError(f"uniform needs finite [low, high] with low <= high, got {list(self.uniform)}")
        return self

    def draw(self, rng: np.random.Generator):
        return float(rng.uniform(*self.uniform))


class Integers(_Strict):
    integers: tuple[int, int]

    @model_validator(mode="after")
    def _ordered(self):
        if self.integers[0] >= self.integers[1]:
            raise ValueError(f"integers needs [low, high) with low < high, got {list(self.integers)}")
        return self

    def draw(self, rng: np.random.Generator):
        return int(rng.integers(*self.integers))


Distribution = Annotated[Union[Grid, Choice, Uniform, Integers], Field(union_mode="left_to_right")]

# parameter -> what it sets (documentation; :func:`_apply` does it)
KNOWN = {
    "link_profile": "link.profile (netem/<name>.yaml)",
    "valve_offset_m": "scene.robot_valve: the operator's valve moved this far (random direction)",
    "valve_rotation_deg": "scene.robot_valve: the operator's valve turned this much (random axis)",
    "cut_at_fraction": "link.cut_at_fraction",
    "operator_seed": "the run's seed",
    "operator_speed": "operator.speed",
    "restore_policy": "engine.restore_policy",
    "codec": "the operator stream's coding (link.codec: raw, deadband, predictive)",
}


class Case(BaseModel):
    """One case of a sweep: its index, seeds, drawn parameters and the scenario to run."""

    index: int
    case_seed: int
    run_seed: int
    params: dict[str, Any]
    scenario: Scenario
    robot_valve: list[float]


class SweepSpec(_Strict):
    name: str = Field(pattern=r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$")
    description: str = ""
    base: str = Field(description="base scenario: a name under scenarios/ or a path")
    overrides: dict[str, Any] = Field(default_factory=dict, description="dotted scenario fields set in every case")
    parameters: dict[str, Distribution] = Field(min_length=1)
    cases: int | None = Field(default=None, ge=1, le=MAX_CASES, description="default: one case per grid point")
    seed: int = Field(default=0, ge=0)
    path: str | None = Field(default=None, exclude=True, description="where the spec was read from")

    @model_validator(mode="after")
    def _check(self):
        n_grid = self.grid_size
        if self.cases is None:
            if not self.grid_names:
                raise ValueError("give `cases` when no parameter is a grid")
            self.cases = n_grid
        if n_grid > MAX_CASES:
            raise ValueError(f"the grid has {n_grid} points, more than {MAX_CASES}")
        for name in self.parameters:
            if name not in KNOWN and "." not in name and name not in Scenario.model_fields:
                raise ValueError(f"unknown parameter {name!r}: known are {', '.join(KNOWN)}, or a (dotted) scenario field")
        return self

    # ------------------------------------------------------------------ grid
    @property
    def grid_names(self) -> list[str]:
        return [k for k, d in self.parameters.items() if isinstance(d, Grid)]

    @property
    def grid_size(self) -> int:
        return math.prod(len(self.parameters[k].grid) for k in self.grid_names)

    def grid_point(self, index: int) -> dict[str, Any]:
        names = self.grid_names
        point, rest = {}, index % max(1, self.grid_size)
        for name in reversed(names):  # mixed radix, the last parameter fastest
            values = self.parameters[name].grid
            point[name] = values[rest % len(values)]
            rest //= len(values)
        return {k: point[k] for k in names}

    # ------------------------------------------------------------------ cases
    def base_scenario(self) -> Scenario:
        base = load_scenario(_resolve(self.base, self.path))
        return _apply_fields(base, self.overrides, "overrides") if self.overrides else base

    def case(self, index: int, base: Scenario | None = None) -> Case:
        if not 0 <= index < self.cases:
            raise ValueError(f"case {index} is not in spec {self.name!r} (cases 0..{self.cases - 1})")
        base = base or self.base_scenario()
        case_seed = int(np.random.SeedSequence([self.seed, index]).generate_state(1)[0])
        rng = np.random.default_rng(case_seed)
        params = self.grid_point(index)
        for name, dist in self.parameters.items():  # random draws in the spec's order
            if not isinstance(dist, Grid):
                params[name] = dist.draw(rng)
        params = {k: params[k] for k in self.parameters}
        sc, valve = _apply(base, params, rng, self.path)
        run_seed = int(params.get("operator_seed", case_seed))
        sc = sc.model_copy(update={"name": f"{self.name}-{index}"})
        return Case(index=index, case_seed=case_seed, run_seed=run_seed, params=params, scenario=sc, robot_valve=valve)

    def fingerprint(self) -> str:
        """What a resumed run must match: the spec and the base scenario it expands."""
        h = hashlib.sha256(self.model_dump_json().encode())
        h.update(self.base_scenario().model_dump_json().encode())
        return h.hexdigest()[:16]

    def replay_command(self, index: int) -> str:
        return f"fathom sim {self.path or self.name + '.yaml'} --case {index}"


def _resolve(ref: str, spec_path: str | None) -> str:
    """A path in a spec: beside the spec, else in the project; a bare name is left as is."""
    p = Path(ref)
    if p.suffix and not p.is_absolute():
        for root in ([Path(spec_path).parent] if spec_path else []) + [ROOT]:
            if (root / p).exists():
                return str(root / p)
    return ref


def _set(doc: dict, dotted: str, value, where: str) -> None:
    keys = dotted.split(".")
    node = doc
    for k in keys[:-1]:
        if not isinstance(node.get(k), dict):
            raise ValueError(f"{where}: {dotted!r} is not a scenario field")
        node = node[k]
    if keys[-1] not in node:
        raise ValueError(f"{where}: {dotted!r} is not a scenario field")
    node[keys[-1]] = value


def _validated(doc: dict, where: str) -> Scenario:
    try:
        return Scenario.model_validate(doc)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(str(x) for x in e['loc'])}: {e['msg']}" for e in exc.errors())
        raise ValueError(f"{where}: {problems}") from None


def _apply_fields(sc: Scenario, fields: dict, where: str) -> Scenario:
    doc = sc.model_dump()
    for k, v in fields.items():
        _set(doc, k, v, where)
    return _validated(doc, where)


def _apply(base: Scenario, params: dict, rng: np.random.Generator, spec_path: str | None) -> tuple[Scenario, list[float]]:
    from fathom.tphsmm import quaternion as quat

    doc = base.model_dump()
    where = f"case parameters {params}"
    for name, v in params.items():
        if name == "link_profile":
            doc["link"]["profile"] = v if str(v).endswith(".yaml") else f"netem/{v}.yaml"
        elif name == "cut_at_fraction":
            doc["link"]["cut_at_fraction"] = v
            doc["link"]["outages"] = []
        elif name == "operator_speed":
            doc["operator"]["speed"] = v
        elif name == "restore_policy":
            doc["engine"]["restore_policy"] = v
        elif name == "codec":
            doc["link"]["codec"] = v
        elif name in ("operator_seed", "valve_offset_m", "valve_rotation_deg"):
            pass
        else:
            _set(doc, name, v, where)
    if "valve_offset_m" in params or "valve_rotation_deg" in params:
        v = np.asarray(base.scene.operator_valve, dtype=float)
        d = rng.normal(size=3)
        d *= float(params.get("valve_offset_m", 0.0)) / np.linalg.norm(d)
        axis = rng.normal(size=3)
        q = quat.mul(quat.from_axis_angle(axis, np.radians(float(params.get("valve_rotation_deg", 0.0)))), v[3:])
        doc["scene"]["robot_valve"] = np.concatenate([v[:3] + d, q]).tolist()
    sc = _validated(doc, where)
    return sc, list(sc.scene.robot_valve)


def load_spec(path: str | Path) -> SweepSpec:
    """A sweep spec from YAML, with a clear error naming the file and the field if invalid."""
    p = Path(path)
    if not p.exists() and not p.suffix and (ROOT / "sweeps" / f"{p.name}.yaml").exists():
        p = ROOT / "sweeps" / f"{p.name}.yaml"
    if not p.exists():
        raise FileNotFoundError(f"sweep spec not found: {path}")
    doc = read_mapping(p, "sweep spec")
    doc.setdefault("name", p.stem)
    try:
        rel = p.resolve().relative_to(Path.cwd().resolve())
    except ValueError:
        rel = p.resolve()
    doc["path"] = str(rel)
    try:
        spec = SweepSpec(**doc)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(str(x) for x in e['loc'])}: {e['msg']}" for e in exc.errors())
        raise ValueError(f"sweep spec {p}: {problems}") from None
    spec.base_scenario()  # the base must load
    spec.case(0)  # and the first case must build (unknown fields, bad values)
    return spec


def is_spec(path: str | Path) -> bool:
    """Whether a YAML file is a sweep spec (it has ``parameters`` and ``base``), not a scenario."""
    p = Path(path)
    if p.suffix not in (".yaml", ".yml") or not p.exists():
        return False
    try:
        doc = read_mapping(p, "file")
    except Exception:
        return False
    return "parameters" in doc and "base" in doc


def grid_values(spec: SweepSpec, name: str) -> list | None:
    d = spec.parameters[name]
    return list(d.grid) if isinstance(d, Grid) else list(d.choice) if isinstance(d, Choice) else None


__all__ = ["SweepSpec", "Case", "load_spec", "is_spec", "KNOWN", "Grid", "Choice", "Uniform", "Integers", "grid_values"]
