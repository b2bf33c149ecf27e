"""compose runs each service as `fathom up` does: the same scenario-derived flags and settings.

`fathom up`'s launch list is captured from fathom.orchestration.runner.up.run_up itself, with its process
launcher and supervisor replaced by recorders (nothing starts), and compared with what
compose.yaml plus docker/scenario_exec.py give each container.
"""

import pytest

from composetestlib import ROOT, load_script

import fathom.orchestration.runner.up as up
from fathom.orchestration.cli import build_parser
from fathom.scenario import SCENARIO_DIR, load_scenario

SCENARIOS = sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))
# Flags whose values differ by deployment on purpose: endpoints, paths in the run folder or
# volumes, and how the operator is handed its scenario (a dumped file vs the name).
PLACE = {"router", "onshore", "offshore", "listen", "run_dir", "stats_file", "store_dir", "cache_dir", "scenario", "state_file", "out"}


class _Recorder:
    def __init__(self, run_dir, env=None):
        self.env, self.specs, self.running = dict(env or {}), [], []
        _Recorder.last = self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def start(self, spec, timeout=60.0):
        self.specs.append(spec)

    def start_all(self, specs, timeout=60.0, should_stop=None, on_start=None, on_ready=None):
        self.specs.extend(specs)


class _NoSupervisor:
    def __init__(self, *a, **k):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def attach(self, *a, **k):
        return self

    def run(self, *a, **k):
        return "recorded"

    def finish(self, *a, **k):
        return None


def up_launch(scenario, tmp_path, monkeypatch):
    monkeypatch.setattr(up, "Deployment", _Recorder)
    monkeypatch.setattr(up, "Supervisor", _NoSupervisor)
    up.run_up(load_scenario(scenario), runs_dir=tmp_path / "runs", registry_dir=tmp_path / "registry",
              progress=lambda *_: None)
    rec = _Recorder.last
    return rec.env, {s.name: s for s in rec.specs}


def _opts(parser, argv):
    args = vars(parser.parse_args(argv))
    return {k: v for k, v in args.items() if not k.startswith("_") and v is not None}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_compose_gives_every_service_what_up_gives(scenario, compose_doc, tmp_path, monkeypatch):
    exec_mod = load_script("scenario_exec")
    parser = build_parser()
    env, specs = up_launch(scenario, tmp_path, monkeypatch)
    services = compose_doc["services"]
    # watch is up's own supervisor; the console profile (a person) has its test below
    assert set(specs) == set(services) - {"watch", "prepare", "watch-person", "console"}
    for name, spec in specs.items():
        svc = services[name]
        command = [a.replace("${FATHOM_SCENARIO:-mixed-geo}", scenario) for a in svc["command"]]
        extra_env = {}
        if "entrypoint" in svc:
            argv, extra_env = exec_mod.command(command, {"FATHOM_SCENARIO": scenario})
            command = argv[1:]
        ours, theirs = _opts(parser, command), _opts(parser, spec.args)
        missing = set(theirs) - set(ours)
        assert not missing, f"{name}: fathom up passes {sorted(missing)} that compose does not"
        for dest, value in theirs.items():
            if dest not in PLACE:
                assert ours[dest] == value, f"{name} --{dest}: compose {ours[dest]!r}, fathom up {value!r}"
        own_env = {**svc.get("environment", {}), **extra_env}  # the container's own, then the scenario's
        assert spec.env == {k: own_env.get(k) for k in spec.env}, name
        # started in the same order: what it waits for under compose, it waits for under up
        # (prepare and the judge are compose's own services: up does their work itself)
        assert set(spec.needs) == set(svc.get("depends_on", {})) - {"prepare", "watch"}, name
    # the settings every process gets: same names (values are per run / per container)
    common = set(services["arm"]["environment"]) | {"MUJOCO_GL"}
    assert set(env) <= common, f"fathom up sets {sorted(set(env) - common)} that compose does not"
    assert "MUJOCO_GL=egl" in (ROOT / "Dockerfile").read_text()


def test_the_console_profile_runs_the_console_up_runs_for_a_person(compose_doc, tmp_path, monkeypatch):
    """`fathom up --operator console` and compose's console: the same service on the same
    island, its scenario from the same mapping; compose gives no token file (a new token at each
    start, in the log on the host) and serves its published port's origin."""
    monkeypatch.setattr(up, "Deployment", _Recorder)
    monkeypatch.setattr(up, "Supervisor", _NoSupervisor)
    up.run_up(load_scenario("mixed-geo"), runs_dir=tmp_path / "runs", registry_dir=tmp_path / "registry",
              progress=lambda *_: None, operator="console")
    specs = {s.name: s for s in _Recorder.last.specs}
    assert "operator" not in specs and "console" in specs
    exec_mod = load_script("scenario_exec")
    svc = compose_doc["services"]["console"]
    argv, _ = exec_mod.command([a.replace("${FATHOM_CONSOLE_PORT:-8765}", "8765") for a in svc["command"]],
                               {"FATHOM_SCENARIO": "mixed-geo"})
    parser = build_parser()
    ours, theirs = _opts(parser, argv[1:]), _opts(parser, specs["console"].args)
    assert ours["command"] == theirs["command"] == "console"
    assert set(specs["console"].needs) == set(svc["depends_on"]) - {"watch-person"}
    assert set(theirs) - set(ours) == {"token_file"}
    assert specs["console"].env.get("FATHOM_ZENOH_USER") == svc["environment"]["FATHOM_ZENOH_USER"] == "operator"
