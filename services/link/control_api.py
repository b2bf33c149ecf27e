"""The link's control API, the service's end (the request format, the reply's signature and
the client: :mod:`fathom.services.link.control`): cut, restore, re-profile, stats, finish."""

from __future__ import annotations

import json
import logging

import zenoh

from fathom.services.link.control import parse_request, sign_reply
from fathom.services.link.profile import load_profile, parse_profile
from fathom.wire import keys

log = logging.getLogger("fathom.link")


class ControlAPI:
    """The control requests of :class:`~fathom.services.link.service.LinkService`, taken by
    its worker thread (``control`` items from the ``fathom/link/control`` queryable)."""

    def _control(self, query: zenoh.Query) -> None:
        """One control request: an authenticated one gets a signed reply bound to it (also a
        refusal: ``ok`` false); an unauthenticated one an unsigned error reply."""
        try:
            payload = None if query.payload is None else query.payload.to_bytes()
            att = None if query.attachment is None else query.attachment.to_bytes()
            if self.key is not None:
                cause = self._control_verifier.check(keys.LINK_CONTROL, payload or b"", att, self.wall())
                if cause is not None:
                    query.reply_err(json.dumps({"ok": False, "error": f"request not authenticated ({cause})"}).encode())
                    return
            try:
                reply = self._apply_control(parse_request(payload, str(query.parameters)))
            except ValueError as exc:  # ControlError, ProfileError: the reply says what was wrong
                reply = {"ok": False, "error": str(exc)}
            body, tag = sign_reply(self._reply_signer, att, reply, self.wall())
            query.reply(keys.LINK_CONTROL, body, attachment=tag)
        finally:
            query.drop()

    def _apply_control(self, request: dict) -> dict:
        op, now = request["op"], self.clock()
        if op == "cut":
            self.core.cut(now, request.get("duration_s"))
            log.warning("link CUT (%s)", f"{request['duration_s']} s" if request.get("duration_s") else "until restore")
        elif op == "restore":
            self.core.restore(now)
            log.warning("link restored")
        elif op == "set_profile":
            spec = request["profile"]
            profile = load_profile(spec) if isinstance(spec, str) else parse_profile(spec)
            self.core.set_profile(now, profile)
            log.warning("link profile set to %s", profile.name)
        elif op == "finish" and self.final_stats is None:
            # the judge ends the run: its accounting ends here, written now, kept at stop
            self.final_stats = self._final_body()
            self._write_final()
            log.info("run finished: accounting of %.1f s final", self.final_stats.get("elapsed_s", 0.0))
        reply = {"ok": True, "op": op, "state": self.core.state(now), "profile": self.core.profile.name}
        if op == "stats":
            reply["stats"] = self._stats_body()
        elif op == "finish":
            reply["stats"] = self.final_stats
        return reply
