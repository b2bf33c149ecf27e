"""compose.yaml keeps the deployment's shape, and every command it runs parses with the real CLI."""

import os
import re
from pathlib import Path

import pytest

from fathom.orchestration.cli import build_parser
from fathom.scenario import SCENARIO_DIR, load_scenario

from composetestlib import ROOT, load_script

SERVICES = {"router-onshore", "router-offshore", "registry", "link", "arm", "engine", "operator", "watch", "mcap",
            "watch-person", "console", "robot"}
ISLAND = {"router-onshore": "onshore", "registry": "onshore", "operator": "onshore",
          "console": "onshore",  # (and console-host, its published port's own network: test_compose_console)
          "router-offshore": "offshore", "arm": "offshore", "engine": "offshore", "robot": "offshore"}
SCENARIOS = sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def _running(doc):
    """The fathom processes (prepare only sets up the key and the run folder)."""
    return {name: svc for name, svc in doc["services"].items() if name != "prepare"}


def test_services_and_islands(compose_doc):
    services = _running(compose_doc)
    assert set(services) == SERVICES
    assert compose_doc["networks"]["onshore"]["internal"] and compose_doc["networks"]["offshore"]["internal"]
    for name, svc in services.items():
        nets = set(svc["networks"])
        if name in ("link", "watch", "watch-person", "mcap"):  # only the link (and the judges and the MCAP recorder, who only listen) see both islands
            assert nets == {"onshore", "offshore"}, name
        elif name == "console":
            assert nets == {"onshore", "console-host"}, name
        else:
            assert nets == {ISLAND[name]}, name


def test_prepare_comes_first_offline_and_stays(compose_doc):
    prepare = compose_doc["services"]["prepare"]
    assert prepare["network_mode"] == "none" and "networks" not in prepare
    assert prepare["volumes"] == ["keys:/data/keys", "runs:/data/runs"]  # the only writer of the key
    assert prepare["healthcheck"]["test"] == ["CMD", "python", "/opt/fathom/docker/healthcheck.py", "prepared"]
    assert prepare["entrypoint"][-1].endswith("docker/prepare.py")
    assert "--serve" in prepare["command"]  # no exit: --exit-code-from would stop the run
    for name in ("registry", "link", "arm"):  # every key reader waits for it (the rest via these)
        assert compose_doc["services"][name]["depends_on"]["prepare"] == {"condition": "service_healthy"}


def test_every_service_writes_this_run_into_current(compose_doc):
    services = compose_doc["services"]
    for name, svc in services.items():
        assert "runs:/data/runs" in svc["volumes"], name
        assert svc["environment"]["FATHOM_RUN_DIR"] == "/data/runs/current", name
    assert services["watch"]["command"][services["watch"]["command"].index("--out") + 1] == "/data/runs/current"
    link = services["link"]["command"]
    assert link[link.index("--stats-file") + 1] == "/data/runs/current/link_stats.json"
    # the arm's loop: a lower nice value set as root, then the service user (scenario_exec.py)
    assert services["arm"]["cap_add"] == ["SYS_NICE"] and services["arm"]["environment"]["FATHOM_EXEC_NICE"] == "-10"
    # the documented copy takes this run only
    doc = (ROOT / "docs" / "compose.md").read_text()
    assert ':/data/runs/current/. ' in doc and ':/data/run/.' not in doc


def test_health_init_and_ordering(compose_doc):
    services = _running(compose_doc)
    all_services = compose_doc["services"]
    for name, svc in services.items():
        assert svc["init"] is True, name
        test = svc["healthcheck"]["test"]
        assert test[0] == "CMD" and test[2].endswith("docker/healthcheck.py"), name
        for dep, cond in svc.get("depends_on", {}).items():
            assert dep in all_services and cond == {"condition": "service_healthy"}, (name, dep)
    # the start order of fathom up: routers, registry and link, arm, engine, judge, operator
    assert "router-onshore" in services["registry"]["depends_on"]
    assert {"router-onshore", "router-offshore"} <= set(services["link"]["depends_on"])
    assert {"registry", "link", "arm"} <= set(services["engine"]["depends_on"])
    assert "watch" in services["operator"]["depends_on"]


def test_auth_on_and_state_in_volumes(compose_doc):
    for name, svc in compose_doc["services"].items():
        env = svc.get("environment", {})
        assert env.get("FATHOM_AUTH_KEY_FILE") == "/data/keys/link.key", name
        assert "FATHOM_INSECURE_DEV" not in env and "FATHOM_AUTH_KEY" not in env, name
    mounts = {name: {m.split(":")[0]: m.split(":")[1] for m in svc["volumes"]} for name, svc in compose_doc["services"].items()}
    assert mounts["registry"]["registry"] == "/data/registry"
    assert mounts["engine"]["engine-cache"] == "/data/cache"
    assert set(compose_doc["volumes"]) >= {"keys", "registry", "engine-cache", "runs"}
    text = (ROOT / "compose.yaml").read_text() + (ROOT / "Dockerfile").read_text()
    assert not re.search(r"-----BEGIN|[0-9a-f]{64}", text), "no key or certificate is committed"


def _expand(arg: str, scenario: str) -> str:
    return arg.replace("${FATHOM_SCENARIO:-mixed-geo}", scenario)


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_every_command_parses(compose_doc, scenario):
    exec_mod = load_script("scenario_exec")
    parser = build_parser()
    for name, svc in _running(compose_doc).items():
        given = [_expand(a, scenario) for a in svc["command"]]
        if svc.get("entrypoint") == ["fathom"] or "entrypoint" not in svc:
            argv = given
        else:
            assert svc["entrypoint"][-1].endswith("docker/scenario_exec.py"), name
            # (the ros2 profile's robot runs with the ROS 2 backend only)
            argv, _env = exec_mod.command(given, {"FATHOM_SCENARIO": scenario, **({"FATHOM_ARM_BACKEND": "ros2"} if name == "robot" else {})})
            argv = argv[1:]  # drop the program name
        args = parser.parse_args(argv)
        assert args.command == given[0], name


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_scenario_flags_are_the_scenarios(scenario):
    exec_mod = load_script("scenario_exec")
    sc = load_scenario(scenario)
    parser = build_parser()
    arm = parser.parse_args(exec_mod.command(["arm"], {"FATHOM_SCENARIO": scenario})[0][1:])
    assert [float(v) for v in arm.valve_pose.split()] == pytest.approx(sc.scene.robot_valve, abs=1e-12)
    assert arm.frame_noise_pos_std == sc.scene.perception_noise_m
    assert arm.camera_rate_hz == (25.0 if sc.operator.mode == "direct" else 0.0)
    link = parser.parse_args(exec_mod.command(["link"], {"FATHOM_SCENARIO": scenario})[0][1:])
    assert link.profile == str(sc.path(sc.link.profile)) and (ROOT / link.profile).exists()
    cmd, env = exec_mod.command(["engine"], {"FATHOM_SCENARIO": scenario})
    assert parser.parse_args(cmd[1:]).restore_policy == sc.engine.restore_policy
    assert float(env["FATHOM_ENGINE_OPERATOR_TIMEOUT_S"]) == sc.engine.operator_timeout_s
    # compose's own environment wins over the scenario's
    _, env = exec_mod.command(["engine"], {"FATHOM_SCENARIO": scenario, "FATHOM_ENGINE_OPERATOR_TIMEOUT_S": "9"})
    assert env["FATHOM_ENGINE_OPERATOR_TIMEOUT_S"] == "9"
    op = parser.parse_args(exec_mod.command(["operator"], {"FATHOM_SCENARIO": scenario})[0][1:])
    assert op.scenario == scenario and op.run_for_s > sc.time_limit_s + sc.operator.start_delay_s


def test_scenario_exec_rejects_bad_input(capsys, monkeypatch):
    exec_mod = load_script("scenario_exec")
    with pytest.raises(ValueError, match="no scenario settings for service 'watch'"):
        exec_mod.command(["watch"], {})
    monkeypatch.delenv("FATHOM_SCENARIO", raising=False)
    assert exec_mod.main(["--print", "arm"]) == 0  # --print: shows the command, never execs
    assert "--valve-pose" in capsys.readouterr().out
    monkeypatch.setenv("FATHOM_SCENARIO", "no-such-scenario")
    assert exec_mod.main(["--print", "arm"]) == 2
    assert "scenario not found: no-such-scenario" in capsys.readouterr().err
    assert exec_mod.main([]) == 2


def test_rt_overlay_gives_only_the_arm_a_budget_and_sys_nice():
    import yaml

    overlay = yaml.safe_load((ROOT / "docker" / "compose.rt.yaml").read_text())
    assert set(overlay["services"]) == {"arm"}
    arm = overlay["services"]["arm"]
    # a budget well inside the daemon's (ci-compose starts dockerd with 950000 us/s)
    assert 0 < arm["cpu_rt_runtime"] <= 950000 and arm["cpu_rt_period"] == 1000000
    assert arm["environment"] == {"FATHOM_EXEC_KEEP_SYS_NICE": "1"}
    assert "ulimits" not in arm  # raising RLIMIT_RTPRIO needs CAP_SYS_RESOURCE, which a daemon may lack
    ci = (ROOT / "docker" / "ci-compose.sh").read_text()
    assert "-f docker/compose.rt.yaml" in ci and "--cpu-rt-runtime=950000" in ci


@pytest.mark.skipif(os.geteuid() != 0 or not Path("/usr/bin/python3").exists(), reason="needs root and a system python")
def test_scenario_exec_keeps_only_sys_nice_for_the_service_user(tmp_path):
    """As the container does it: root drops to an unprivileged user keeping CAP_SYS_NICE as its
    one ambient capability, and the exec'd process may then take SCHED_FIFO (and nothing more)."""
    import shutil
    import subprocess

    script = tmp_path / "scenario_exec.py"
    shutil.copy(ROOT / "docker" / "scenario_exec.py", script)
    tmp_path.chmod(0o755)
    script.chmod(0o644)
    child = ("import os; os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10)); "
             "st = open('/proc/self/status').read(); "
             "print(os.getuid(), st.split('CapAmb:')[1].split()[0], st.split('CapEff:')[1].split()[0])")
    code = (f"import os, sys; sys.path.insert(0, {str(tmp_path)!r}); import scenario_exec as se; "
            "se.SERVICE_USER = 'nobody'; os.environ['FATHOM_EXEC_KEEP_SYS_NICE'] = '1'; se.drop_root(None); "
            f"os.execv('/usr/bin/python3', ['/usr/bin/python3', '-c', {child!r}])")
    out = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=30)
    assert out.returncode == 0, out.stderr
    uid, ambient, effective = out.stdout.strip().splitlines()[-1].split()
    assert int(uid) != 0
    assert int(ambient, 16) == int(effective, 16) == 1 << 23  # CAP_SYS_NICE alone
