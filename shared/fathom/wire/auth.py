"""Authentication for everything that crosses the link: HMAC-SHA256 tags, end to end.

The sender signs, the receiver verifies; the link in between forwards payload and attachment
untouched and needs no key. The tag travels in the Zenoh *attachment* so the payload stays the
codec's bytes:

    envelope (37 B) = uint8 version | 4 B sender id | uint64 seq | float64 stamp | 16 B tag
    tag = HMAC-SHA256(key, domain | key expression | payload length | payload | envelope head)[:16]

A compact envelope (27 B, version 2) signs the coded operator stream, where the
envelope was a third of each packet; it keeps every check of version 1:

    compact (27 B) = uint8 version 2 | 4 B sender id | uint32 seq | uint48 stamp (ms, rounded down)
                     | 12 B tag (HMAC-SHA256 over the same fields, truncated to 96 bits)

The receiver rejects, and counts by cause: ``malformed`` (no or short envelope, unknown
version), ``bad_tag`` (forged or tampered: key expression, payload, seq or stamp changed),
``stale`` (stamp older than ``max_age_s`` or further than ``max_future_s`` ahead of its clock)
and ``replay`` (a seq already seen from that sender, or older than the sliding window). It
never raises on bad input. :func:`sender_of` reads an accepted envelope's sender id (random
per :class:`Signer`, so per process start: how a judge that sees no processes sees a restart).

Every key is signed, the offshore-local ones too (an unsigned ``ArmTarget`` must not move the
arm). The tag key is derived from the pre-shared key per *scope* (:func:`scope_of`): ``link``
for what crosses the satellite link, ``offshore`` and ``onshore`` for each island's local keys
(:func:`derive_key`, HMAC-SHA256 with a domain label), so a tag made for one island's key never
verifies on the other's. Everyone holding the key file can derive every scope: the scopes
separate domains, they do not separate trust between services.

Replays across a receiver's restart: a receiver built with ``not_before`` (its start, on the
senders' wall clock) refuses stamps older than that (cause ``stale``), so whatever was sent
before it started, and so before its windows were empty, cannot be replayed into it. Messages
sent after it started are in its windows. The window's shift is bounded: a jump larger than
the window clears it instead of shifting by the jump.

Keys: a pre-shared key from the file named by the settings' ``auth_key_file`` or, failing
that, the ``FATHOM_AUTH_KEY`` environment variable. :func:`require_key` is the one check every
service runs at start: no key means refuse to start, unless ``insecure_dev`` is set, in which
case messages carry an all-zero tag and a keyless :class:`Verifier` skips the tag check (it
still rejects malformed, stale and replayed messages).
"""

from __future__ import annotations

import hashlib
import hmac
import logging
import math
import os
import secrets
import struct
from collections import Counter, OrderedDict
from pathlib import Path
from typing import Any, Mapping

from fathom.wire import keys
from fathom.wire.codec import WireError, as_bytes

ENV_KEY = "FATHOM_AUTH_KEY"
MIN_KEY_BYTES = 16
TAG_BYTES = 16
ENVELOPE_VERSION = 1
_HEAD = struct.Struct("<B4sQd")
ENVELOPE_BYTES = _HEAD.size + TAG_BYTES
COMPACT_VERSION = 2
COMPACT_TAG_BYTES = 12
_COMPACT_HEAD = struct.Struct("<B4sIIH")  # version, sender, seq, stamp ms low 32 bits, high 16 bits
COMPACT_ENVELOPE_BYTES = _COMPACT_HEAD.size + COMPACT_TAG_BYTES
_DOMAIN = b"fathom-auth-v1\x00"
_NO_TAG = bytes(TAG_BYTES)

REJECT_CAUSES = ("malformed", "bad_tag", "stale", "replay")

log = logging.getLogger(__name__)


class AuthConfigError(ValueError):
    """No usable pre-shared key (and no explicit insecure development flag)."""


# ---------------------------------------------------------------- keys


def _check_key(key: bytes, where: str) -> bytes:
    if len(key) < MIN_KEY_BYTES:
        raise AuthConfigError(f"pre-shared key from {where} is {len(key)} B; at least {MIN_KEY_BYTES} B are required")
    return key


def load_key(
    auth_key_file: str | Path | None = None, environ: Mapping[str, str] | None = None
) -> bytes | None:
    """The pre-shared key: the file's content (surrounding whitespace stripped), else the env var."""
    if auth_key_file is not None:
        path = Path(auth_key_file)
        try:
            key = path.read_bytes().strip()
        except OSError as exc:
            raise AuthConfigError(f"cannot read auth key file {path}: {exc.strerror or exc}") from None
        return _check_key(key, f"file {path}")
    if environ is None:
        from fathom.environment import environment

        value = environment().auth_key
    else:
        value = environ.get(ENV_KEY)
    if value:
        return _check_key(value.encode(), f"${ENV_KEY}")
    return None


def require_key(settings: Any = None, *, auth_key_file: str | Path | None = None, insecure_dev: bool = False) -> bytes | None:
    """The start-up check every service runs, with its settings' ``auth_key_file``/``insecure_dev``.

    Returns the key, or ``None`` in explicit insecure development mode; raises
    :class:`AuthConfigError` when there is no key and no insecure flag.
    """
    if settings is not None:
        auth_key_file = getattr(settings, "auth_key_file", auth_key_file)
        insecure_dev = bool(getattr(settings, "insecure_dev", insecure_dev))
    key = load_key(auth_key_file)
    if key is not None:
        return key
    if insecure_dev:
        log.warning("no pre-shared key: running in INSECURE development mode (messages are not authenticated)")
        return None
    raise AuthConfigError(
        f"no pre-shared key: set ${ENV_KEY}, or auth_key_file (env FATHOM_AUTH_KEY_FILE), "
        "or pass the explicit insecure development flag (insecure_dev / --insecure-dev)"
    )


def write_key_file(path: str | Path) -> Path:
    """Create a new random key file (64 hex chars), readable by its owner only."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(secrets.token_hex(32) + "\n")
    return path


# ---------------------------------------------------------------- scopes

SCOPES = ("link", "offshore", "onshore")
_KEY_DOMAIN = b"fathom-key-v1\x00"
# Keys that never cross the link, per island (fathom.wire.keys lists them).
_OFFSHORE_LOCAL = frozenset(keys.OFFSHORE_LOCAL)
_ONSHORE_LOCAL = frozenset(keys.ONSHORE_LOCAL)


def derive_key(master: bytes, scope: str) -> bytes:
    """The tag key of one scope, from the pre-shared key (HMAC-SHA256 with a domain label)."""
    if scope not in SCOPES:
        raise ValueError(f"unknown key scope {scope!r}; expected one of {', '.join(SCOPES)}")
    return hmac.new(master, _KEY_DOMAIN + scope.encode(), hashlib.sha256).digest()


def scope_of(key_expr: str) -> str:
    """``offshore``/``onshore`` for an island's local keys, ``link`` for everything else."""
    if key_expr in _OFFSHORE_LOCAL:
        return "offshore"
    if key_expr in _ONSHORE_LOCAL:
        return "onshore"
    return "link"


class _ScopedKeys:
    """The derived keys of one pre-shared key, computed once."""

    __slots__ = ("master", "_by_scope")

    def __init__(self, master: bytes):
        self.master = master
        self._by_scope = {scope: derive_key(master, scope) for scope in SCOPES}

    def for_key(self, key_expr: str) -> bytes:
        return self._by_scope[scope_of(key_expr)]


# ---------------------------------------------------------------- tags


def _tag(keys_: "_ScopedKeys | None", key_expr: str, payload: bytes, head: bytes, size: int = TAG_BYTES) -> bytes:
    if keys_ is None:
        return _NO_TAG[:size]
    mac = hmac.new(keys_.for_key(key_expr), _DOMAIN, hashlib.sha256)
    mac.update(key_expr.encode())
    mac.update(b"\x00")
    mac.update(struct.pack("<Q", len(payload)))
    mac.update(payload)
    mac.update(head)  # its version byte separates the two envelopes' tags
    return mac.digest()[:size]


class Signer:
    """Signs outgoing messages of one sender; the seq increments per message."""

    def __init__(self, key: bytes | None, sender_id: bytes | None = None):
        self.key = key
        self._keys = None if key is None else _ScopedKeys(key)
        self.sender_id = sender_id if sender_id is not None else secrets.token_bytes(4)
        if len(self.sender_id) != 4:
            raise ValueError("sender_id must be 4 bytes")
        self.seq = 0

    def sign(self, key_expr: str, payload: bytes, stamp: float, *, compact: bool = False) -> bytes:
        """The attachment for ``payload`` put on ``key_expr`` at sender time ``stamp``;
        ``compact``: the 27 B envelope (seq and stamp must fit its uint32 and uint48 ms)."""
        self.seq += 1
        if compact:
            ms = math.floor(float(stamp) * 1000.0)  # never later than it was sent (not_before holds)
            if not (0 <= ms < 1 << 48 and self.seq <= 0xFFFFFFFF):
                raise ValueError("compact envelope: stamp or seq out of range")
            head = _COMPACT_HEAD.pack(COMPACT_VERSION, self.sender_id, self.seq, ms & 0xFFFFFFFF, ms >> 32)
            return head + _tag(self._keys, key_expr, bytes(payload), head, COMPACT_TAG_BYTES)
        head = _HEAD.pack(ENVELOPE_VERSION, self.sender_id, self.seq, float(stamp))
        return head + _tag(self._keys, key_expr, bytes(payload), head)


def sender_of(attachment: Any) -> bytes | None:
    """The 4 B sender id of an envelope (either version), else None; never raises.

    Read from the envelope as is, without checking its tag: call it only on a message the
    :class:`Verifier` accepted. Each :class:`Signer` draws its id at random when it is made, so a
    new id on a stream one process signs means a new process (a restart)."""
    try:
        envelope = as_bytes(attachment)
    except (WireError, TypeError, ValueError):
        return None
    if len(envelope) == ENVELOPE_BYTES and envelope[0] == ENVELOPE_VERSION:
        return bytes(envelope[1:5])
    if len(envelope) == COMPACT_ENVELOPE_BYTES and envelope[0] == COMPACT_VERSION:
        return bytes(envelope[1:5])
    return None


class _Window:
    """Sliding replay window over one sender's sequence numbers (as in IPsec/DTLS)."""

    __slots__ = ("highest", "bits")

    def __init__(self) -> None:
        self.highest = -1
        self.bits = 0  # bit i set: seq (highest - i) already seen

    def accept(self, seq: int, size: int) -> bool:
        if seq > self.highest:
            shift = seq - self.highest
            # bounded: a jump past the window forgets it (shifting would allocate shift/8 bytes)
            self.bits = 1 if shift >= size else ((self.bits << shift) | 1) & ((1 << size) - 1)
            self.highest = seq
            return True
        offset = self.highest - seq
        if offset >= size or self.bits >> offset & 1:
            return False
        self.bits |= 1 << offset
        return True


class Verifier:
    """Checks incoming messages; counts every accept and every rejection by cause."""

    def __init__(
        self,
        key: bytes | None,
        *,
        max_age_s: float = 10.0,
        max_future_s: float = 2.0,
        window: int = 1024,
        max_senders: int = 256,
        not_before: float | None = None,
    ):
        """``not_before``: refuse stamps before it (the receiver's start), so messages sent
        before this verifier existed cannot be replayed into it after a restart."""
        self.key = key
        self._keys = None if key is None else _ScopedKeys(key)
        self.not_before = not_before
        self.max_age_s = max_age_s
        self.max_future_s = max_future_s
        self.window = window
        self.max_senders = max_senders
        self.counts: Counter[str] = Counter({c: 0 for c in ("accepted", *REJECT_CAUSES)})
        # Only authentic senders get a window, so forged sender ids cannot fill this. Evicting
        # the least recent one is safe because the stale check bounds how old a replay can be.
        self._senders: OrderedDict[bytes, _Window] = OrderedDict()

    @property
    def rejected(self) -> int:
        return sum(self.counts[c] for c in REJECT_CAUSES)

    def check(self, key_expr: str, payload: Any, attachment: Any, now: float) -> str | None:
        """``None`` if the message is authentic and fresh, else the rejection cause."""
        cause = self._check(key_expr, payload, attachment, now)
        self.counts[cause or "accepted"] += 1
        return cause

    def verify(self, key_expr: str, payload: Any, attachment: Any, now: float) -> bool:
        return self.check(key_expr, payload, attachment, now) is None

    def _check(self, key_expr: str, payload: Any, attachment: Any, now: float) -> str | None:
        try:
            envelope = as_bytes(attachment)
            payload = as_bytes(payload)
        except WireError:
            return "malformed"
        if not isinstance(key_expr, str):
            key_expr = str(key_expr)  # a zenoh.KeyExpr
        if len(envelope) == ENVELOPE_BYTES:
            head, tag = envelope[: _HEAD.size], envelope[_HEAD.size :]
            version, sender, seq, stamp = _HEAD.unpack(head)
            if version != ENVELOPE_VERSION:
                return "malformed"
        elif len(envelope) == COMPACT_ENVELOPE_BYTES:
            head, tag = envelope[: _COMPACT_HEAD.size], envelope[_COMPACT_HEAD.size :]
            version, sender, seq, ms_lo, ms_hi = _COMPACT_HEAD.unpack(head)
            if version != COMPACT_VERSION:
                return "malformed"
            stamp = (ms_lo | ms_hi << 32) / 1000.0
        else:
            return "malformed"
        if self._keys is not None and not hmac.compare_digest(tag, _tag(self._keys, key_expr, payload, head, len(tag))):
            return "bad_tag"
        # NaN stamps fail both comparisons below, so test the accepted range positively.
        if not (now - self.max_age_s <= stamp <= now + self.max_future_s):
            return "stale"
        if self.not_before is not None and not stamp >= self.not_before:
            return "stale"
        window = self._senders.get(sender)
        if window is None:
            window = self._senders[sender] = _Window()
            if len(self._senders) > self.max_senders:
                self._senders.popitem(last=False)
        self._senders.move_to_end(sender)
        if not window.accept(seq, self.window):
            return "replay"
        return None
