#!/usr/bin/env bash
# The compose deployment, for real, as CI runs it on a fresh Debian machine (as root):
#   1. Debian's docker.io + docker-compose (apt) if missing; dockerd started by hand if not up
#   2. the base image from a debootstrap rootfs (docker/build-base.sh; no registry needed)
#   3. the fathom image, with this machine's CA bundle as a BuildKit secret when there is one
#   4. `compose up --exit-code-from watch` for the scenario (fresh volumes: a new key), verdict
#   5. `compose down -v`, always; logs printed on any failure; exit non-zero on any failure
# Idempotent: leftovers of an earlier run (same project name) are removed first.
#
#   bash docker/ci-compose.sh                       # mixed-geo
#   FATHOM_SCENARIO=cut-midway bash docker/ci-compose.sh
# Settings (env): FATHOM_SCENARIO, FATHOM_CI_TIMEOUT_S (compose up limit, default 420),
# FATHOM_CA_BUNDLE (default /etc/ssl/certs/ca-certificates.crt), FATHOM_CI_OUT (where the
# verdict and link accounting are copied, default runs/compose-ci), FATHOM_CI_KEEP_DOCKERD=1.
set -euo pipefail
cd "$(dirname "$0")/.."
t_start=$SECONDS
scenario="${FATHOM_SCENARIO:-mixed-geo}"
limit="${FATHOM_CI_TIMEOUT_S:-420}"
ca="${FATHOM_CA_BUNDLE:-/etc/ssl/certs/ca-certificates.crt}"
out="${FATHOM_CI_OUT:-runs/compose-ci}"
project="fathom-ci"
export FATHOM_SCENARIO="$scenario" COMPOSE_PROJECT_NAME="$project"
# A fresh Rerun recording id per run; the first service to start writes the run's start instant.
FATHOM_RECORDING_ID="$(cat /proc/sys/kernel/random/uuid)"
export FATHOM_RECORDING_ID
mkdir -p "$(dirname "$out")"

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

# The client that builds with BuildKit: a client with the buildx plugin, else Debian's own client,
# whose built-in BuildKit needs no plugin (a newer client without buildx refuses --secret).
docker=docker
if ! docker buildx version >/dev/null 2>&1 && [ -x /usr/bin/docker ]; then docker=/usr/bin/docker; fi
export DOCKER="$docker"

started_dockerd=""
if ! "$docker" info >/dev/null 2>&1; then
    [ "$(id -u)" = 0 ] || die "no Docker daemon is reachable and this is not root (cannot start dockerd)"
    # a daemon killed earlier leaves its pid file behind, and dockerd refuses to start over it
    if [ -f /var/run/docker.pid ] && ! kill -0 "$(cat /var/run/docker.pid)" 2>/dev/null; then
        rm -f /var/run/docker.pid
    fi
    say "starting dockerd (log: /var/log/fathom-dockerd.log)"
    setsid dockerd >/var/log/fathom-dockerd.log 2>&1 < /dev/null &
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
    fi
    "${compose[@]}" down -v --remove-orphans >/dev/null 2>&1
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
secret=()
if [ -s "$ca" ]; then secret=(--secret "id=ca,src=$ca"); fi
DOCKER_BUILDKIT=1 "$docker" build --progress=plain "${secret[@]}" -t fathom:latest . >"$out.build.log" 2>&1 \
    || { tail -n 60 "$out.build.log" >&2; die "image build (full log: $out.build.log)"; }
say "fathom image: $((SECONDS - t)) s ($("$docker" image inspect -f '{{.Size}}' fathom:latest | awk '{printf "%.2f GB", $1/1e9}'))"

# ---- 4. run the scenario
"${compose[@]}" down -v --remove-orphans >/dev/null 2>&1 || true  # a fresh key and empty volumes
t=$SECONDS
say "compose up: scenario $scenario (limit $limit s)"
set +e
timeout "$limit" "${compose[@]}" up --no-build --no-color --exit-code-from watch
rc=$?
set -e
say "compose up: exit $rc after $((SECONDS - t)) s"

# After the stop: the services' recording parts -> /data/run/recording.rrd (as fathom up does,
# for `fathom view RUN`), and the bandwidth report again from the accounting the link wrote as it
# stopped (complete, with the profile's caps; the judge's copy came from a live stats request).
"${compose[@]}" run --rm --no-deps --entrypoint python watch -c "$(cat <<'PY'
from pathlib import Path
from fathom.telemetry import merge_run
from fathom.services.link.report import bandwidth_report
print("recording:", merge_run("/data/run"))
stats = Path("/data/run/link_stats.json")
if stats.exists():
    bandwidth_report(stats, stats.parent)
PY
)" || echo "[ci-compose] recording merge / bandwidth report failed (the verdict stands)" >&2
rm -rf "$out" && mkdir -p "$out"
watch_id="$("${compose[@]}" ps -q watch 2>/dev/null || true)"
[ -n "$watch_id" ] && "$docker" cp "$watch_id:/data/run/." "$out/" 2>/dev/null || true
[ -f "$out/result.json" ] || die "no result.json from the watch service (compose up exit $rc)"
cat "$out/result.json"; echo
[ "$rc" = 0 ] || die "compose up exited $rc (124: the $limit s limit)"
grep -Eq '"success": *true' "$out/result.json" || die "result.json does not report success"
say "SUCCESS: $scenario under compose; verdict and link accounting in $out/"
