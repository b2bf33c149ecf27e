"""Runtime control of the link over Zenoh (the queryable ``fathom/link/control`` on both
islands): what chaos tests and operators use to cut, restore, re-profile and inspect it.

Request: a get on ``LINK_CONTROL`` whose payload is JSON ``{"op": ..., ...}`` (or selector
parameters ``?op=cut;duration_s=5``), signed like every other message when the link has a key:

    {"op": "cut", "duration_s": 5.0}      duration optional: until restore
    {"op": "restore"}
    {"op": "set_profile", "profile": "netem/leo.yaml"}   or an inline profile mapping
    {"op": "stats"}                        the accounting body
    {"op": "finish"}                       end the run's accounting: the final body (with its
                                           timeline and profile) is written to the stats file
                                           and returned; forwarding goes on until the link stops
    {"op": "state"}                        "up" | "cut" | "outage"

Reply: JSON ``{"ok": true, "state": ..., ...}``; a refused request gets a Zenoh error reply
with JSON ``{"ok": false, "error": "..."}``.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

from fathom.wire import keys
from fathom.wire.auth import Signer

OPS = ("cut", "restore", "set_profile", "stats", "state", "finish")


class ControlError(ValueError):
    """A control request that cannot be carried out (the reply names why)."""


def parse_request(payload: bytes | None, parameters: str = "") -> dict[str, Any]:
    """The request as a dict with a valid ``op``; :class:`ControlError` otherwise."""
    request: dict[str, Any] = {}
    for part in filter(None, parameters.split(";")):
        name, _, value = part.partition("=")
        request[name] = value
    if payload:
        try:
            body = json.loads(payload)
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise ControlError(f"control payload is not JSON: {exc}") from None
        if not isinstance(body, dict):
            raise ControlError("control payload must be a JSON object")
        request.update(body)
    op = request.get("op")
    if op not in OPS:
        raise ControlError(f"unknown control op {op!r}; expected one of {', '.join(OPS)}")
    if "duration_s" in request and request["duration_s"] is not None:
        try:
            request["duration_s"] = float(request["duration_s"])
        except (TypeError, ValueError):
            raise ControlError("duration_s must be a number") from None
        if not (math.isfinite(request["duration_s"]) and request["duration_s"] > 0):
            raise ControlError("duration_s must be a positive number")
    if op == "set_profile" and not isinstance(request.get("profile"), (str, dict)):
        raise ControlError("set_profile needs 'profile': a file path or an inline profile mapping")
    return request


def request_link(session, op: str, *, key: bytes | None = None, timeout_s: float = 5.0, **args) -> dict:
    """Client side: send one control request on ``session``'s island and return the reply.

    Raises :class:`ControlError` if the link refuses or does not answer within ``timeout_s``.
    """
    payload = json.dumps({"op": op, **args}).encode()
    attachment = Signer(key).sign(keys.LINK_CONTROL, payload, time.time())
    replies = session.get(keys.LINK_CONTROL, payload=payload, attachment=attachment, timeout=timeout_s)
    for reply in replies:
        if reply.ok is not None:
            return json.loads(reply.ok.payload.to_bytes())
        try:
            error = json.loads(reply.err.payload.to_bytes()).get("error", "refused")
        except (ValueError, AttributeError):
            error = reply.err.payload.to_bytes().decode(errors="replace")
        raise ControlError(f"link refused {op}: {error}")
    raise ControlError(f"no link answered {op} on {keys.LINK_CONTROL} within {timeout_s} s")
