"""Link profiles: the YAML files in ``netem/``, validated by pydantic (format in docs/link.md).

A profile describes each direction (``uplink`` onshore -> offshore, ``downlink`` back) and the
events both directions share (outages, LEO handovers). Times in profiles are in the units
their names say (``_ms``, ``_s``, ``_kbps`` = kilobit/s, ``_bytes``); the core converts to SI.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from fathom.yamlio import read_mapping

NonNeg = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
Pos = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
Prob = Annotated[float, Field(ge=0.0, le=1.0)]


class ProfileError(ValueError):
    """A link profile that cannot be read or is not valid."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Jitter(_Strict):
    """Random delay added to the fixed latency. ``ms`` is the spread: the standard deviation
    (normal), the half-width (uniform) or the mean (exponential, one-sided)."""

    distribution: Literal["none", "normal", "uniform", "exponential"] = "none"
    ms: NonNeg = 0.0


class NoLoss(_Strict):
    model: Literal["none"] = "none"


class BernoulliLoss(_Strict):
    model: Literal["bernoulli"]
    p: Prob


class GilbertElliottLoss(_Strict):
    """Two-state burst loss, per message. Give either the transition probabilities
    (``p_good_bad``, ``p_bad_good``) or the target ``loss_rate`` and ``mean_burst`` (messages),
    which assume ``loss_good`` = 0 and ``loss_bad`` = 1."""

    model: Literal["gilbert_elliott"]
    p_good_bad: Prob | None = None
    p_bad_good: Annotated[float, Field(gt=0.0, le=1.0)] | None = None
    loss_good: Prob = 0.0
    loss_bad: Prob = 1.0
    loss_rate: Annotated[float, Field(gt=0.0, lt=1.0)] | None = None
    mean_burst: Annotated[float, Field(ge=1.0)] | None = None

    @model_validator(mode="after")
    def _one_form(self):
        direct = self.p_good_bad is not None and self.p_bad_good is not None
        target = self.loss_rate is not None and self.mean_burst is not None
        if direct == target:
            raise ValueError("give either p_good_bad and p_bad_good, or loss_rate and mean_burst")
        if target and (self.loss_good, self.loss_bad) != (0.0, 1.0):
            raise ValueError("loss_rate/mean_burst assume loss_good = 0 and loss_bad = 1")
        return self

    def transitions(self) -> tuple[float, float]:
        """(P(good -> bad), P(bad -> good)) per message."""
        if self.p_good_bad is not None:
            return self.p_good_bad, self.p_bad_good
        r = 1.0 / self.mean_burst  # mean sojourn in bad = 1 / r
        p = self.loss_rate * r / (1.0 - self.loss_rate)  # stationary P(bad) = p / (p + r)
        if p > 1.0:
            raise ValueError("loss_rate and mean_burst cannot both hold (P(good -> bad) > 1)")
        return p, r


Loss = Annotated[Union[NoLoss, BernoulliLoss, GilbertElliottLoss], Field(discriminator="model")]


class Direction(_Strict):
    latency_ms: NonNeg = 0.0
    jitter: Jitter = Jitter()
    reorder: bool = False  # let jitter reorder messages (off: delivery is FIFO)
    bandwidth_kbps: Pos | None = None  # None: unlimited
    bucket_bytes: Pos | None = None  # token-bucket depth; default: 50 ms at the rate, >= 1500 B
    queue_bytes: Pos | None = None  # bounded queue waiting for bandwidth; default: 1 s at the rate
    loss: Loss = NoLoss()

    def bucket(self) -> float:
        if self.bucket_bytes is not None:
            return self.bucket_bytes
        return max(1500.0, self.bandwidth_kbps * 1000 / 8 * 0.05) if self.bandwidth_kbps else float("inf")

    def queue(self) -> float:
        if self.queue_bytes is not None:
            return self.queue_bytes
        return max(16_000.0, self.bandwidth_kbps * 1000 / 8) if self.bandwidth_kbps else 4_000_000.0


class Window(_Strict):
    start_s: NonNeg
    duration_s: Pos


class RandomOutages(_Strict):
    """Alternating up/down periods with exponential durations of the given means."""

    mean_up_s: Pos
    mean_down_s: Pos
    max_down_s: Pos | None = None  # clip long draws (e.g. "gaps up to 70 s")


class Outages(_Strict):
    scheduled: list[Window] = []
    random: RandomOutages | None = None
    trace: Path | None = None  # CSV of down windows: start_s,end_s (relative to profile start)


class Handover(_Strict):
    """Periodic handover events (LEO): extra latency and extra loss for a short window."""

    period_s: Pos
    duration_s: Pos
    offset_s: NonNeg = 0.0
    extra_latency_ms: NonNeg = 0.0
    loss: Prob = 0.0


class Profile(_Strict):
    name: str
    description: str = ""
    overhead_bytes: NonNeg = 0.0  # per-message constant (headers the satellite modem adds)
    # Keys as Zenoh carries a declared key expression: in full the first time a key crosses a
    # direction (and again after a cut), then as a numeric id (zenoh-protocol's ExprId, a u16:
    # KEY_ID_BYTES). False: every message pays its whole key.
    key_ids: bool = False
    uplink: Direction = Direction()
    downlink: Direction = Direction()
    outages: Outages = Outages()
    handover: Handover | None = None
    # Drop priority by key expression prefix: 0 is kept longest; unlisted keys get 5.
    priorities: dict[str, Annotated[int, Field(ge=0, le=9)]] = {}
    default_priority: Annotated[int, Field(ge=0, le=9)] = 5
    heartbeat_hz: Pos = 2.0
    # Liveness from the data itself: a direction that delivered a message in the last
    # heartbeat period sends no heartbeat over the link; the link's receiving end publishes it
    # there, on its own island (0 B on the link). An idle direction sends it through the shaped
    # path as before, so a cut still shows as missing heartbeats. False: always over the link.
    heartbeat_idle_only: bool = True
    # Per-key budget: one key may hold at most this share of a direction's queue, so a burst on
    # one key (camera frames, registry replies) leaves room for the others (cause key_budget).
    # A single message over the share goes when its key has nothing queued (a model file's
    # reply larger than half the queue would otherwise never cross).
    key_queue_share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5

    def direction(self, name: str) -> Direction:
        return self.uplink if name == "uplink" else self.downlink

    def priority(self, key: str) -> int:
        best, length = self.default_priority, -1
        for prefix, prio in self.priorities.items():
            if key.startswith(prefix) and len(prefix) > length:
                best, length = prio, len(prefix)
        return best


def parse_profile(data: dict, base_dir: Path | None = None) -> Profile:
    try:
        profile = Profile.model_validate(data)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(map(str, e['loc'])) or '<root>'}: {e['msg']}" for e in exc.errors())
        raise ProfileError(f"invalid link profile: {problems}") from None
    trace = profile.outages.trace
    if trace is not None and not trace.is_absolute() and base_dir is not None:
        candidate = base_dir / trace
        if candidate.exists():
            outages = profile.outages.model_copy(update={"trace": candidate})
            profile = profile.model_copy(update={"outages": outages})
    return profile


def load_profile(path: str | Path) -> Profile:
    """Read and validate a profile file; :class:`ProfileError` names what is wrong."""
    path = Path(path)
    try:
        data = read_mapping(path, "link profile", error=ProfileError)
    except FileNotFoundError:
        raise ProfileError(f"link profile not found: {path}") from None
    try:
        return parse_profile(data, base_dir=path.parent)
    except ProfileError as exc:
        raise ProfileError(f"{path}: {exc}") from None
