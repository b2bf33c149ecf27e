#!/usr/bin/env bash
# Break the satellite link of a running `docker compose up`, two ways:
#
#   docker/chaos.sh cut [SECONDS]       # the link's control API: an outage (restores itself after SECONDS)
#   docker/chaos.sh restore             # end a cut now
#   docker/chaos.sh state               # the link's state and counters (JSON)
#   docker/chaos.sh unplug [SIDE] [SECONDS]
#                                       # pull the link container off the SIDE network (default
#                                       # offshore) with `docker network disconnect`; with SECONDS,
#                                       # plug it back in after that long
#   docker/chaos.sh plug [SIDE]         # `docker network connect` it again
#   docker/chaos.sh pause [SERVICE] [SECONDS]
#                                       # freeze a container (`docker pause`, default the link);
#                                       # with SECONDS, `docker unpause` it after that long
#   docker/chaos.sh unpause [SERVICE]
#
# The first is the outage the link simulates (its shaper drops everything, heartbeats stop, the
# engine sees the link go down). The second is a real network failure under the link process: its
# Zenoh session to that island's router loses its TCP connection until the network comes back.
# Run from the checkout (or set COMPOSE_FILE / COMPOSE_PROJECT_NAME as for compose itself).
# Every command needs the stack running: on a stopped one it says so and exits 1.
set -euo pipefail
shopt -s inherit_errexit  # a failed check inside $(...) stops the script too
cd "$(dirname "$0")/.."
docker="${DOCKER:-docker}"
if docker compose version >/dev/null 2>&1; then compose=(docker compose); else compose=(docker-compose); fi

# The id of SERVICE's container, if it is running (compose ps -q also lists stopped ones).
running() {
    local service="${1:-link}" id state
    id="$("${compose[@]}" ps -q "$service" 2>/dev/null || true)"
    state="$([ -n "$id" ] && "$docker" inspect -f '{{.State.Status}}' "$id" 2>/dev/null || true)"
    case "$state" in
        running|paused) echo "$id" ;;
        "") echo "chaos: no $service container here (is 'docker compose up' running in this checkout?)" >&2; exit 1 ;;
        *) echo "chaos: the $service container is $state, not running (start the stack: docker compose up)" >&2; exit 1 ;;
    esac
}
link_container() { running link; }

# The compose network called SIDE of the link's project (found by compose's labels, so the
# project name's spelling does not matter).
network() {
    local side="$1" project name id
    case "$side" in onshore|offshore) ;; *) echo "chaos: SIDE is onshore or offshore, not '$side'" >&2; exit 2 ;; esac
    id="$(link_container)"
    project="$("$docker" inspect -f '{{index .Config.Labels "com.docker.compose.project"}}' "$id")"
    name="$("$docker" network ls -q --filter "label=com.docker.compose.project=$project" \
            --filter "label=com.docker.compose.network=$side" | head -n1)"
    [ -n "$name" ] || { echo "chaos: no '$side' network in compose project '$project'" >&2; exit 1; }
    "$docker" network inspect -f '{{.Name}}' "$name"
}

control() {  # fathom link --control OP inside the link container: it has the key and both islands
    local id
    id="$(link_container)"
    if [ "$("$docker" inspect -f '{{.State.Paused}}' "$id")" = true ]; then
        echo "chaos: the link container is paused: 'docker/chaos.sh unpause' first" >&2; exit 1
    fi
    "${compose[@]}" exec -T link fathom link --control "$@" --via tcp/router-onshore:7447 \
        || { rc=$?; echo "chaos: the link did not carry out '$1' (exit $rc; output above)" >&2; exit "$rc"; }
}

cmd="${1:-}"; shift || true
case "$cmd" in
    cut)
        if [ -n "${1:-}" ]; then control cut --duration-s "$1"; else control cut; fi ;;
    restore|state|stats)
        control "$cmd" ;;
    unplug)
        side="${1:-offshore}"; seconds="${2:-}"
        net="$(network "$side")"; id="$(link_container)"
        "$docker" network disconnect "$net" "$id"
        echo "chaos: link unplugged from $net"
        if [ -n "$seconds" ]; then
            sleep "$seconds"
            "$docker" network connect --alias link "$net" "$id"
            echo "chaos: link plugged back into $net after $seconds s"
        fi ;;
    plug)
        side="${1:-offshore}"
        net="$(network "$side")"; id="$(link_container)"
        "$docker" network connect --alias link "$net" "$id"
        echo "chaos: link plugged back into $net" ;;
    pause)
        service="${1:-link}"; seconds="${2:-}"
        id="$(running "$service")"
        "$docker" pause "$id" >/dev/null
        echo "chaos: $service paused"
        if [ -n "$seconds" ]; then
            sleep "$seconds"
            "$docker" unpause "$id" >/dev/null
            echo "chaos: $service unpaused after $seconds s"
        fi ;;
    unpause)
        service="${1:-link}"
        id="$(running "$service")"
        "$docker" unpause "$id" >/dev/null
        echo "chaos: $service unpaused" ;;
    *)
        # the comment block at the top, up to its first non-comment line
        awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0" >&2
        exit 2 ;;
esac
