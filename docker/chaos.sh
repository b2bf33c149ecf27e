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
#
# The first is the outage the link simulates (its shaper drops everything, heartbeats stop, the
# engine sees the link go down). The second is a real network failure under the link process: its
# Zenoh session to that island's router loses its TCP connection until the network comes back.
# Run from the checkout (or set COMPOSE_FILE / COMPOSE_PROJECT_NAME as for compose itself).
set -euo pipefail
cd "$(dirname "$0")/.."
docker="${DOCKER:-docker}"
if docker compose version >/dev/null 2>&1; then compose=(docker compose); else compose=(docker-compose); fi

link_container() {
    local id
    id="$("${compose[@]}" ps -q link)"
    [ -n "$id" ] || { echo "chaos: no running link container (is 'docker compose up' running here?)" >&2; exit 1; }
    echo "$id"
}

# The compose network called SIDE of the link's project (found by compose's labels, so the
# project name's spelling does not matter).
network() {
    local side="$1" project name
    case "$side" in onshore|offshore) ;; *) echo "chaos: SIDE is onshore or offshore, not '$side'" >&2; exit 2 ;; esac
    project="$("$docker" inspect -f '{{index .Config.Labels "com.docker.compose.project"}}' "$(link_container)")"
    name="$("$docker" network ls -q --filter "label=com.docker.compose.project=$project" \
            --filter "label=com.docker.compose.network=$side" | head -n1)"
    [ -n "$name" ] || { echo "chaos: no '$side' network in compose project '$project'" >&2; exit 1; }
    "$docker" network inspect -f '{{.Name}}' "$name"
}

control() {  # fathom link --control OP inside the link container: it has the key and both islands
    "${compose[@]}" exec -T link fathom link --control "$@" --via tcp/router-onshore:7447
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
    *)
        sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2
        exit 2 ;;
esac
