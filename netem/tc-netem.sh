#!/usr/bin/env bash
# Apply one direction of a fathom link profile to a network interface with Linux tc netem,
# where the kernel has the netem qdisc (optional: fathom's own link service does the shaping
# and no test depends on this). Only latency, jitter, Bernoulli/Gilbert-Elliott loss and the
# rate map onto netem; outages and handovers do not.
#
#   netem/tc-netem.sh PROFILE.yaml uplink|downlink IFACE [--dry-run]
#   netem/tc-netem.sh --clear IFACE
set -euo pipefail

if [[ "${1:-}" == "--clear" ]]; then
  exec tc qdisc del dev "${2:?interface}" root
fi
profile="${1:?profile yaml}" direction="${2:?uplink|downlink}" iface="${3:?interface}"
dry="${4:-}"

args=$(python3 - "$profile" "$direction" <<'PY'
import sys
from fathom.services.link.profile import load_profile, GilbertElliottLoss, BernoulliLoss
p = load_profile(sys.argv[1])
d = p.direction(sys.argv[2])
out = [f"delay {d.latency_ms}ms"]
if d.jitter.distribution != "none" and d.jitter.ms > 0:
    dist = {"normal": "normal", "uniform": "", "exponential": "pareto"}[d.jitter.distribution]
    out.append(f"{d.jitter.ms}ms" + (f" distribution {dist}" if dist else ""))
if isinstance(d.loss, BernoulliLoss):
    out.append(f"loss {100 * d.loss.p}%")
elif isinstance(d.loss, GilbertElliottLoss):
    pgb, pbg = d.loss.transitions()
    # netem's gemodel arguments, in %: p (good->bad), r (bad->good), 1-h (loss probability
    # in the bad state), 1-k (loss probability in the good state)
    out.append(f"loss gemodel {100 * pgb}% {100 * pbg}% {100 * d.loss.loss_bad}% {100 * d.loss.loss_good}%")
if d.bandwidth_kbps:
    out.append(f"rate {d.bandwidth_kbps}kbit")
if not d.reorder:
    out.append("limit 100000")
print(" ".join(out))
PY
)
cmd=(tc qdisc replace dev "$iface" root netem $args)
if [[ "$dry" == "--dry-run" ]]; then
  echo "${cmd[@]}"
else
  "${cmd[@]}"
fi
