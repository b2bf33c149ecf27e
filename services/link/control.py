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

Reply: JSON ``{"ok": true, "state": ..., ...}``, or ``{"ok": false, "error": "..."}`` for a
request the link refused, signed by the link and bound to the request it answers: the tag
covers the request's own envelope and the reply (:func:`sign_reply`), so a reply cannot be
forged, nor replayed as the answer to another request; :func:`request_link` verifies it
(:func:`verify_reply`) and skips any reply that does not verify. A request that is itself not
authenticated gets an unsigned Zenoh error reply (``reply_err`` carries no attachment), which
the client reports as a refusal, never as an answer.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

import zenoh

from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier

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


def sign_reply(signer: Signer, request_attachment: bytes | None, reply: dict, stamp: float) -> tuple[bytes, bytes]:
    """The link's side: (payload, attachment) of a reply to the request that carried
    ``request_attachment``; the tag covers that envelope, then the payload."""
    payload = json.dumps(reply).encode()
    return payload, signer.sign(keys.LINK_CONTROL_REPLY, (request_attachment or b"") + payload, stamp)


def verify_reply(key: bytes | None, request_attachment: bytes, payload: bytes, attachment: bytes | None,
                 now: float) -> str | None:
    """The client's side: None if ``payload`` is the link's signed, fresh reply to the request
    that carried ``request_attachment``, else why not (a :class:`Verifier` cause)."""
    return Verifier(key).check(keys.LINK_CONTROL_REPLY, request_attachment + payload, attachment, now)


def request_link(session, op: str, *, key: bytes | None = None, timeout_s: float = 5.0, **args) -> dict:
    """Client side: send one control request on ``session``'s island and return the reply.

    Raises :class:`ControlError` if the link refuses, or no reply that verifies arrives within
    ``timeout_s`` (an unsigned or forged reply is skipped and named in the error).
    """
    payload = json.dumps({"op": op, **args}).encode()
    attachment = Signer(key).sign(keys.LINK_CONTROL, payload, time.time())
    # every reply, unconsolidated: Zenoh's default keeps one reply per key, so a rogue answering
    # on the same key could otherwise hide the link's
    replies = session.get(keys.LINK_CONTROL, payload=payload, attachment=attachment, timeout=timeout_s,
                          consolidation=zenoh.ConsolidationMode.NONE)
    skipped = []
    for reply in replies:
        if reply.ok is None:
            try:
                error = json.loads(reply.err.payload.to_bytes()).get("error", "refused")
            except (ValueError, AttributeError):
                error = reply.err.payload.to_bytes().decode(errors="replace")
            raise ControlError(f"link refused {op}: {error} (unsigned refusal)")
        body = reply.ok.payload.to_bytes()
        att = reply.ok.attachment
        cause = verify_reply(key, attachment, body, None if att is None else att.to_bytes(), time.time())
        if cause is not None:
            skipped.append(cause)
            continue
        try:
            answer = json.loads(body)
        except ValueError:
            skipped.append("not JSON")
            continue
        if not isinstance(answer, dict):
            skipped.append("not a JSON object")
            continue
        if answer.get("ok") is False:
            raise ControlError(f"link refused {op}: {answer.get('error', 'refused')}")
        return answer
    extra = f" (replies skipped, not verified: {', '.join(skipped)})" if skipped else ""
    raise ControlError(f"no link answered {op} on {keys.LINK_CONTROL} within {timeout_s} s{extra}")
