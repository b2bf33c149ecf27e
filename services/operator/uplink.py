"""What an operator station puts on the uplink and what it keeps of it: one step's outputs,
signed (a coded state as its packet), and the true stream with the encoder's counts for the
run's reconstruction error. The scripted operator and the console both use it."""

from __future__ import annotations

import time

from fathom.spool import save_run_file
from fathom.wire import keys
from fathom.wire.auth import Signer
from fathom.wire.codec import encode

from .core import OperatorOutputs


def publish(session, signer: Signer, out: OperatorOutputs, *, coded: bool) -> None:
    """One step's outputs on the onshore island, signed: frames, the state (with a codec: its
    packet, when there is one) and a command. The scripted operator and the console both put
    theirs through here."""
    state = encode(out.state) if out.state is not None and not coded else out.packet
    for k, payload in ((keys.OPERATOR_FRAMES, out.frames and encode(out.frames)), (keys.OPERATOR_STATE, state),
                       (keys.OPERATOR_COMMAND, out.command and encode(out.command))):
        if payload is not None:  # a coded packet is signed like a message: one tag per packet
            # (the compact 27 B envelope; same checks as the 37 B one)
            compact = k == keys.OPERATOR_STATE and coded
            session.put(k, payload, attachment=signer.sign(k, payload, time.time(), compact=compact))


def write_stream(run_dir, codec: str, encoder, true_stream) -> None:
    """The true stream and the encoder's counts (``operator_stream.json``), for the run's
    reconstruction error (``fathom up``)."""
    st = encoder.stats
    save_run_file(run_dir, "operator_stream.json", {"codec": codec, "samples": st.samples, "packets": st.packets,
                                                    "keyframes": st.keyframes, "hedges": st.hedges, "repeats": st.repeats,
                                                    "payload_bytes": st.bytes},
                  "stream", true_stream)
