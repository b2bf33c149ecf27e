#!/usr/bin/env bash
# The compose deployment, for real, as CI runs it on a fresh Debian machine (as root):
#   1. Debian's docker.io + docker-compose (apt) if missing; dockerd started by hand if not up
#   2. the base image from a debootstrap rootfs (docker/build-base.sh; no registry needed)
#   3. the fathom image with the classic builder (no BuildKit or buildx needed), with this
#      machine's CA bundle in docker/ca/ for pip when there is one (in no layer of the image)
#   4. `compose up --exit-code-from watch` for the scenario (fresh volumes: a new key), then the
#      run folder copied out and checked: the verdict, the bandwidth report (markdown + PNG) and
#      bandwidth_by_mode from the link's final accounting, the recording, the arm loop's timing
#   5. `compose down -v`, always; logs printed on any failure; exit non-zero on any failure
#   6. kill runs: `compose up -d`, the engine's process killed -9 from the host mid-task, Docker
#      restarts it; the judge must still say success and its result.json show the restart; then
#      the same with the offshore router. The engine's kill run drives the arm through ROS 2
#      (FATHOM_ARM_BACKEND=ros2, profile ros2): the valve must turn that way too, the arm node's
#      /joint_states keys (rmw_zenoh's form) be heard on the offshore router and none onshore
# Idempotent: leftovers of an earlier run (same project name) are removed first.
#
#   bash docker/ci-compose.sh                       # mixed-geo
#   FATHOM_SCENARIO=cut-midway bash docker/ci-compose.sh
# Settings (env): FATHOM_SCENARIO, FATHOM_CI_TIMEOUT_S (compose up limit, default 420),
# FATHOM_CA_BUNDLE (default /etc/ssl/certs/ca-certificates.crt), FATHOM_CI_OUT (where the
# verdict and link accounting are copied, default runs/compose-ci; the engine kill run's
# result.json goes to <that>-kill/, another victim's to <that>-kill-<victim>/),
# FATHOM_CI_KEEP_DOCKERD=1, FATHOM_CI_KILL (the kill runs' victims, one run each, space
# separated: "engine router-offshore" by default; arm, link, registry, router-onshore too; none:
# no kill run), FATHOM_CI_KILL_WAIT_S (for mode=mixed, default 120), FATHOM_CI_ROS2_KILL (the
# victim whose kill run uses the ROS 2 arm backend: engine by default; none: every kill run on
# the MuJoCo arm),
# FATHOM_CI_PROJECT (compose project, default fathom-ci), FATHOM_IMAGE (default fathom:latest):
# on a machine shared with other runs, a project and an image tag of this run's own.
set -euo pipefail
cd "$(dirname "$0")/.."
t_start=$SECONDS
scenario="${FATHOM_SCENARIO:-mixed-geo}"
limit="${FATHOM_CI_TIMEOUT_S:-420}"
ca="${FATHOM_CA_BUNDLE:-/etc/ssl/certs/ca-certificates.crt}"
out="${FATHOM_CI_OUT:-runs/compose-ci}"
project="${FATHOM_CI_PROJECT:-fathom-ci}"
image="${FATHOM_IMAGE:-fathom:latest}"
ros2_victim="${FATHOM_CI_ROS2_KILL:-engine}"
export FATHOM_SCENARIO="$scenario" COMPOSE_PROJECT_NAME="$project" FATHOM_IMAGE="$image"
# the profiles every `down` names, so a ROS 2 run's robot goes too
all_profiles="script,ros2"
# A fresh Rerun recording id per run; the first service to start writes the run's start instant.
FATHOM_RECORDING_ID="$(cat /proc/sys/kernel/random/uuid)"
export FATHOM_RECORDING_ID
mkdir -p "$(dirname "$out")"
rm -f "$out.up.log"  # compose up's output of this run only (read back on a failure)

say() { echo "[ci-compose $((SECONDS - t_start))s] $*"; }
die() { echo "[ci-compose] FAILED: $*" >&2; exit 1; }

# ---- 1. engine and compose
if ! command -v dockerd >/dev/null 2>&1 || ! { command -v docker-compose >/dev/null 2>&1 || docker compose version >/dev/null 2>&1; }; then
    [ "$(id -u)" = 0 ] || die "docker is not installed and this is not root: install docker.io and docker-compose"
    say "installing docker.io docker-compose (apt)"
    export DEBIAN_FRONTEND=noninteractive
    apt_log="$(mktemp /tmp/fathom-apt.XXXXXX.log)"
    { apt-get update -q && apt-get install -y -q --no-install-recommends docker.io docker-compose iptables ca-certificates; } \
        >"$apt_log" 2>&1 || { tail -n 30 "$apt_log" >&2; die "apt-get install docker.io docker-compose (log: $apt_log)"; }
fi

# Any client builds the Dockerfile (classic builder: no buildx plugin needed).
docker="${DOCKER:-docker}"
export DOCKER="$docker"

started_dockerd=""
if ! "$docker" info >/dev/null 2>&1; then
    [ "$(id -u)" = 0 ] || die "no Docker daemon is reachable and this is not root (cannot start dockerd)"
    # a daemon killed earlier leaves its pid file behind, and dockerd refuses to start over it
    if [ -f /var/run/docker.pid ] && ! kill -0 "$(cat /var/run/docker.pid)" 2>/dev/null; then
        rm -f /var/run/docker.pid
    fi
    say "starting dockerd (log: /var/log/fathom-dockerd.log)"
    # Where the kernel has RT group scheduling, containers get no real-time time unless the
    # daemon holds a budget to hand out (the arm's loop asks for SCHED_FIFO: docker/compose.rt.yaml)
    rt_flag=()
    [ -f /sys/fs/cgroup/cpu/cpu.rt_runtime_us ] && rt_flag=(--cpu-rt-runtime=950000)
    setsid dockerd "${rt_flag[@]}" >/var/log/fathom-dockerd.log 2>&1 < /dev/null &
    started_dockerd=$!
    for _ in $(seq 1 60); do
        "$docker" info >/dev/null 2>&1 && break
        kill -0 "$started_dockerd" 2>/dev/null || { tail -n 30 /var/log/fathom-dockerd.log >&2; die "dockerd exited"; }
        sleep 1
    done
    "$docker" info >/dev/null 2>&1 || { tail -n 30 /var/log/fathom-dockerd.log >&2; die "dockerd did not answer within 60 s"; }
fi

if docker compose version >/dev/null 2>&1; then compose=(docker compose); else compose=(docker-compose); fi
say "engine $("$docker" version -f '{{.Server.Version}}'), compose: ${compose[*]} ($("${compose[@]}" version --short 2>/dev/null || echo ?))"

cleanup() {
    local rc=$?
    set +e
    if [ "$rc" != 0 ]; then
        echo "---- compose ps / logs (last 150 lines per service) ----" >&2
        "${compose[@]}" ps >&2
        "${compose[@]}" logs --no-color --tail=150 >&2
        # compose's own errors (a container that could not be created or started) come first in
        # its output, far above the services' logs: repeated last, where a reader looks
        if [ -f "$out.up.log" ]; then
            echo "---- compose up's own errors ----" >&2
            grep -i "error" "$out.up.log" | grep -v "^[a-z0-9-]*_[0-9]* *|" | head -n 20 >&2
        fi
    fi
    rm -f docker/ca/ci-host-ca.crt
    COMPOSE_PROFILES="$all_profiles" "${compose[@]}" down -v --remove-orphans >/dev/null 2>&1
    if [ -n "$started_dockerd" ] && [ "${FATHOM_CI_KEEP_DOCKERD:-0}" != 1 ]; then
        kill "$started_dockerd" 2>/dev/null && wait "$started_dockerd" 2>/dev/null
    fi
    say "done, exit $rc"
    exit "$rc"
}
trap cleanup EXIT

# ---- 2. base image, 3. fathom image
t=$SECONDS
bash docker/build-base.sh
say "base image: $((SECONDS - t)) s"
t=$SECONDS
if [ -s "$ca" ]; then cp "$ca" docker/ca/ci-host-ca.crt; fi  # read by the dependency stage only
DOCKER_BUILDKIT=0 "$docker" build -t "$image" . >"$out.build.log" 2>&1 \
    || { tail -n 60 "$out.build.log" >&2; die "image build (full log: $out.build.log)"; }
rm -f docker/ca/ci-host-ca.crt
say "fathom image $image: $((SECONDS - t)) s ($("$docker" image inspect -f '{{.Size}}' "$image" | awk '{printf "%.2f GB", $1/1e9}'))"

# The arm's loop under SCHED_FIFO where the daemon can give its container a real-time budget
# (docker/compose.rt.yaml): a kernel without RT group scheduling needs none; with it, the
# daemon's own cgroup must hold one (dockerd --cpu-rt-runtime). FATHOM_CI_RT=0 leaves it out.
# Read after the builds: dockerd creates its cgroup (and writes the budget) with its first
# container, so a daemon just started by this script shows none before (the loop then ran at
# nice -10 in a fresh CI: 39 % of the steps late).
if [ -f /sys/fs/cgroup/cpu/cpu.rt_runtime_us ] && [ ! -f /sys/fs/cgroup/cpu/docker/cpu.rt_runtime_us ]; then
    "$docker" run --rm --entrypoint true "$image" >/dev/null 2>&1 || true  # a cached build ran none
fi
rt_budget="$(cat /sys/fs/cgroup/cpu/docker/cpu.rt_runtime_us 2>/dev/null || echo 0)"
if [ "${FATHOM_CI_RT:-1}" = 1 ] && [ "$rt_budget" -ge 400000 ]; then
    compose+=(-f compose.yaml -f docker/compose.rt.yaml)
    say "arm loop: SCHED_FIFO overlay (the daemon's real-time budget: $rt_budget us/s)"
else
    say "arm loop: no real-time budget from the daemon ($rt_budget us/s): the loop runs at nice -10"
fi

# ---- 4. run the scenario
compose_up() {
    COMPOSE_PROFILES="$all_profiles" "${compose[@]}" down -v --remove-orphans >/dev/null 2>&1 || true  # a fresh key and empty volumes
    t=$SECONDS
    say "compose up: scenario $scenario (limit $limit s)"
    set +e
    timeout "$limit" "${compose[@]}" up --no-build --no-color --exit-code-from watch 2>&1 | tee "$out.up.log"
    rc=${PIPESTATUS[0]}
    set -e
    say "compose up: exit $rc after $((SECONDS - t)) s"
}
compose_up
# A stack that did not come up at all (compose itself failed within seconds, before the judge
# ran; it has happened, cause unknown) is brought up once more, saying why; a run that started
# and failed is never retried.
if [ "$rc" != 0 ] && [ "$((SECONDS - t))" -lt 60 ] && ! grep -q "^watch_1 *|" "$out.up.log"; then
    say "compose did not bring the stack up; its own errors:"
    grep -i "error" "$out.up.log" | grep -v "^[a-z0-9-]*_[0-9]* *|" | head -n 20 || true
    say "bringing it up once more"
    compose_up
fi

# The run folder as the services and the judge left it (the link's final accounting, the report
# made from it, the recording prepare merged at the stop): this run only, no previous-* runs.
rm -rf "$out" && mkdir -p "$out"
watch_id="$("${compose[@]}" ps -q watch 2>/dev/null || true)"
[ -n "$watch_id" ] && "$docker" cp "$watch_id:/data/runs/current/." "$out/" 2>/dev/null || true
[ -f "$out/result.json" ] || die "no result.json from the watch service (compose up exit $rc)"
cat "$out/result.json"; echo
[ "$rc" = 0 ] || die "compose up exited $rc (124: the $limit s limit)"
python3 - "$out" <<'PY' || die "the run folder is not what fathom up writes (above)"
import json, re, sys
from pathlib import Path
run = Path(sys.argv[1])
res = json.loads((run / "result.json").read_text())
stats = json.loads((run / "link_stats.json").read_text())
problems = []
if not res.get("success"):
    problems.append(f"result.json: success is {res.get('success')} ({res.get('reason')})")
if not res.get("bandwidth") or not res.get("bandwidth_by_mode"):
    problems.append("result.json: bandwidth or bandwidth_by_mode empty")
if not all(body.get("timeline") for body in stats.get("directions", {}).values()) or "profile_config" not in stats:
    problems.append("link_stats.json: not the link's final accounting (no timeline or profile)")
md = (run / "link_stats-bandwidth.md").read_text() if (run / "link_stats-bandwidth.md").exists() else ""
# the report's length of the accounting: "covers t = a .. b s (X s; ..." (on the run clock) or
# "Link accounting over X s" (without one)
m = re.search(r"covers t = [-0-9.]+ \.\. [-0-9.]+ s \(([0-9.]+) s;|Link accounting over ([0-9.]+) s", md)
length = m and float(m.group(1) or m.group(2))
if not m or abs(length - stats.get("elapsed_s", -1)) > 0.05:
    problems.append(f"bandwidth report missing or not made from link_stats.json ({length} s vs {stats.get('elapsed_s')})")
if "unlimited" in md:
    problems.append("bandwidth report without the profile's caps")
for name in ("link_stats-bandwidth.png", "recording.rrd", "arm_stats.json"):
    if not (run / name).is_file() or (run / name).stat().st_size == 0:
        problems.append(f"{name} missing")
loop = res.get("arm_loop") or {}
if not loop.get("steps"):
    problems.append("result.json: no arm loop timing")
if any(p.name.startswith("previous-") for p in run.iterdir()):
    problems.append("earlier runs copied along")
print("[ci-compose] run folder:", ", ".join(sorted(p.name for p in run.iterdir())))
if loop:
    print(f"[ci-compose] arm loop: {loop['late_steps']} of {loop['steps'] + loop['skipped']} steps late "
          f"({100 * loop['late_fraction']:.3f} %), max {loop['max_late_ms']:.2f} ms late, p99 step "
          f"{loop['step_us_p99']:.0f} us ({loop['priority']})")
for p in problems:
    print("[ci-compose] run folder:", p, file=sys.stderr)
sys.exit(1 if problems else 0)
PY
say "SUCCESS: $scenario under compose; the run folder (verdict, report, recording) in $out/"

# ---- 6. a kill under compose: Docker's restart policy and the judge's verdict
# `--exit-code-from watch` stops every container at the first death (compose.yaml, Supervision),
# so this run is detached: up -d, the victim's service process killed -9 from the host once the
# judge says mode=mixed, the judge waited for (its exit code is the verdict), and then its
# result.json must say success and show the restart, as the judge heard it on the wire (a new
# id from the victim: restarts_seen). FATHOM_CI_KILL: the victims, one run each (default the
# engine, then the offshore router; arm, link, registry, router-onshore too: Docker restarts
# each and the judge hears its new id), or none to skip.
victims="${FATHOM_CI_KILL:-engine router-offshore}"
for victim in $victims; do
    case "$victim" in
        none) say "kill run: skipped (FATHOM_CI_KILL=none)"; exit 0 ;;
        arm|engine|link|registry|router-onshore|router-offshore) ;;
        *) die "FATHOM_CI_KILL names arm, engine, link, registry, router-onshore, router-offshore or none, not '$victim'" ;;
    esac
done
mixed_wait="${FATHOM_CI_KILL_WAIT_S:-120}"

# The ROS 2 keys a container's Zenoh session hears on a router in 2 s (its own login, as the
# service in it): rmw_zenoh's /joint_states data keys, one per line
ros2_keys() {  # $1 container, $2 router
"$docker" exec -i "$1" python - "$2" <<'PY'
import sys, time
from fathom.bus import open_session
seen = set()
with open_session(sys.argv[1]) as session:
    sub = session.declare_subscriber("*/**/joint_states/**", lambda sample: seen.add(str(sample.key_expr)))
    time.sleep(2.0)
    sub.undeclare()
print("\n".join(sorted(seen)))
PY
}

kill_run() {  # one kill run: $1 the victim, $2 where its run folder goes, $3 the arm backend (mujoco or ros2)
local victim="$1" kout="$2" backend="${3:-mujoco}" t watch_id victim_id init_pid pid what code wrc keys_off keys_on t_ros2
COMPOSE_PROFILES="$all_profiles" "${compose[@]}" down -v --remove-orphans >/dev/null 2>&1 || true
FATHOM_RECORDING_ID="$(cat /proc/sys/kernel/random/uuid)"
export FATHOM_RECORDING_ID
if [ "$backend" = ros2 ]; then  # the arm behind ROS 2: the robot (profile ros2) and the ROS 2 backend
    export COMPOSE_PROFILES="script,ros2" FATHOM_ARM_BACKEND=ros2
else
    export COMPOSE_PROFILES="script" FATHOM_ARM_BACKEND=""
fi
t=$SECONDS
say "kill run: compose up -d, scenario $scenario, arm backend $backend; kill -9 of the $victim at mode=mixed"
"${compose[@]}" up -d --no-build --no-color >"$out.kill.up.log" 2>&1 \
    || { tail -n 20 "$out.kill.up.log" >&2; die "kill run: compose up -d (log: $out.kill.up.log)"; }
watch_id="$("${compose[@]}" ps -q watch)"
victim_id="$("${compose[@]}" ps -q "$victim")"  # looked up now: compose v1 takes a second to answer
[ -n "$watch_id" ] && [ -n "$victim_id" ] || die "kill run: no watch or $victim container"
# The judge's log from Docker itself (compose v1's `logs` takes a second or more to start, and
# mixed mode lasts ~5 s: a kill that late came after the task was done), read whole each time
# (a `grep -q` on a pipe fails it under pipefail)
until [[ "$("$docker" logs "$watch_id" 2>&1)" == *mode=mixed* ]]; do
    [ "$("$docker" inspect -f '{{.State.Running}}' "$watch_id")" = true ] || die "kill run: the judge ended before mode=mixed"
    [ "$((SECONDS - t))" -lt "$mixed_wait" ] || die "kill run: no mode=mixed from the judge within $mixed_wait s"
    sleep 0.1
done
init_pid="$("$docker" inspect -f '{{.State.Pid}}' "$victim_id")"
# the service's own process: the container's init's child (compose's init: true), else the init
pid="$(ps -o pid= --ppid "$init_pid" 2>/dev/null | head -n1 | tr -d ' ' || true)"
pid="${pid:-$init_pid}"
[ "${pid:-0}" -gt 0 ] || die "kill run: no process for the $victim container"
what="$(tr '\0' ' ' </proc/"$pid"/cmdline 2>/dev/null | cut -c1-60 || true)"
kill -9 "$pid" || die "kill run: kill -9 $pid (the $victim) failed"
say "kill run: killed the $victim (host pid $pid: $what) at $((SECONDS - t)) s after up"
if [ "$backend" = ros2 ]; then  # the arm node's /joint_states: on the offshore router, never onshore
    t_ros2=$SECONDS
    keys_off="$(ros2_keys "$("${compose[@]}" ps -q arm)" tcp/router-offshore:7447)" || die "kill run: cannot listen on the offshore router"
    keys_on="$(ros2_keys "$("${compose[@]}" ps -q registry)" tcp/router-onshore:7447)" || die "kill run: cannot listen on the onshore router"
    say "kill run: /joint_states keys offshore: ${keys_off:-none}; onshore: ${keys_on:-none} ($((SECONDS - t_ros2)) s to listen)"
    [[ "$keys_off" =~ ^0/joint_states/sensor_msgs::msg::dds_::JointState_/RIHS01_[0-9a-f]{64}$ ]] \
        || die "kill run: the ROS 2 arm's /joint_states not heard on the offshore router in rmw_zenoh's form"
    [ -z "$keys_on" ] || die "kill run: ROS 2 keys crossed to the onshore island: $keys_on"
fi
set +e
code="$(timeout "$limit" "$docker" wait "$watch_id")"
wrc=$?
set -e
[ "$wrc" = 0 ] || die "kill run: the judge did not finish within $limit s"
say "kill run: the judge exited $code after $((SECONDS - t)) s; Docker restarted the $victim $("$docker" inspect -f '{{.RestartCount}}' "$victim_id") time(s)"
"${compose[@]}" logs --no-color watch | grep -E "restart|WARNING .* silent|SUCCESS|FAILED" | tail -n 8 || true
rm -rf "$kout" && mkdir -p "$kout"
"$docker" cp "$watch_id:/data/runs/current/." "$kout/" 2>/dev/null || true
[ -f "$kout/result.json" ] || die "kill run: no result.json from the judge"
python3 - "$kout" "$victim" "$code" <<'PY' || die "kill run: not survived, or the restart is not in result.json (above)"
import json, sys
from pathlib import Path
run, victim, code = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
res = json.loads((run / "result.json").read_text())
seen = [r for r in res.get("restarts_seen", []) if r.get("service") == victim]
ttc = res.get("time_to_complete_s")
print(f"[ci-compose] kill run: success {res.get('success')} ({res.get('reason')}), time to complete "
      f"{'-' if ttc is None else f'{ttc:.1f} s'}, restarts_seen {json.dumps(res.get('restarts_seen'))}")
problems = []
if code != "0" or not res.get("success"):
    problems.append(f"the judge exited {code}: {res.get('reason')}")
if not seen:
    problems.append(f"result.json: no restart of the {victim} in restarts_seen")
# the judge's part of the recording, opened at the first restart it heard (supervisor/restarts;
# merged into recording.rrd when the stack stops): there whenever the run records
parts = sorted(p.name for p in (run / "rerun").glob("supervisor*.rrd")) if (run / "rerun").is_dir() else None
if parts is not None and not any((run / "rerun" / p).stat().st_size > 0 for p in parts):
    problems.append("the judge's recording part (rerun/supervisor.rrd) is missing")
print(f"[ci-compose] kill run: the judge's recording part: {', '.join(parts) if parts else 'none'}")
for p in problems:
    print("[ci-compose] kill run:", p, file=sys.stderr)
sys.exit(1 if problems else 0)
PY
say "SUCCESS: $scenario under compose survived a kill -9 of the $victim; its restart in $kout/result.json"
[ "$backend" != ros2 ] || say "SUCCESS: $scenario under compose with the ROS 2 arm backend: the valve turned, /joint_states offshore only"
}

for victim in $victims; do
    backend=mujoco
    [ "$victim" = "$ros2_victim" ] && backend=ros2
    if [ "$victim" = engine ]; then kill_run engine "$out-kill" "$backend"; else kill_run "$victim" "$out-kill-$victim" "$backend"; fi
done
