"""ROV camera for the direct-teleoperation baseline: offscreen render -> JPEG -> ARM_CAMERA,
in its own process, so the 1 kHz loop never shares an interpreter (GIL) or a thread's time
slice with rendering (~3 ms) and encoding (~2 ms).

The loop and the camera share the arm's state through a small shared-memory block, a seqlock:
the loop writes ``qpos`` and the stamp between two increments of a sequence number (odd while
writing), the camera copies them and retries if the number moved meanwhile. The loop's side
costs a few microseconds and never waits. The camera process has its own Zenoh session and
signs its frames with the link's key; it runs at normal priority (nice 0, like the other
services), below the loop's real-time or raised priority.

    python -m fathom.services.arm.camera SHM_NAME   # started by CameraProcess, model on stdin

The GL backend is MUJOCO_GL (inherited; ``fathom arm`` sets egl), chosen when mujoco is first
imported in the camera process.
"""

from __future__ import annotations

import io
import json
import logging
import os
import pickle
import subprocess
import sys
import time
from multiprocessing import shared_memory

import numpy as np

log = logging.getLogger("fathom.arm.camera")

# shared block layout (float64): [seq, stamp, published, failed, ready, qpos...]
_SEQ, _STAMP, _PUBLISHED, _FAILED, _READY, _QPOS = range(6)


def encode_jpeg(rgb: np.ndarray, quality: int) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb).save(buf, format="JPEG", quality=quality)
    return buf.getvalue()


class SharedArmState:
    """The seqlock block: ``write`` for the loop, ``read`` for the camera."""

    def __init__(self, nq: int, name: str | None = None):
        size = 8 * (_QPOS + nq)
        self.owner = name is None
        self.shm = shared_memory.SharedMemory(name=name, create=self.owner, size=size)
        if not self.owner:  # the creator unlinks it; an attaching process must not (Python < 3.13 would)
            from multiprocessing import resource_tracker

            resource_tracker.unregister(self.shm._name, "shared_memory")
        self.buf = np.ndarray((_QPOS + nq,), dtype=np.float64, buffer=self.shm.buf)
        self.nq = nq
        if self.owner:
            self.buf[:] = 0.0

    @property
    def name(self) -> str:
        return self.shm.name

    def write(self, qpos: np.ndarray, stamp: float) -> None:
        b = self.buf
        b[_SEQ] += 1.0  # odd: being written
        b[_QPOS:] = qpos
        b[_STAMP] = stamp
        b[_SEQ] += 1.0

    def read(self) -> tuple[float, np.ndarray, float] | None:
        """(seq, qpos, stamp) of a whole write, None before the first one."""
        b = self.buf
        for _ in range(100):
            seq = b[_SEQ]
            if seq % 2.0 == 1.0:
                continue
            qpos, stamp = b[_QPOS:].copy(), float(b[_STAMP])
            if b[_SEQ] == seq:
                return (seq, qpos, stamp) if seq > 0 else None
        return None

    def close(self) -> None:
        del self.buf
        self.shm.close()
        if self.owner:
            self.shm.unlink()


class CameraProcess:
    """Starts and owns the camera process; the loop calls :meth:`submit` (a seqlock write)."""

    def __init__(self, model, router: str, width: int, height: int, quality: int, rate_hz: float,
                 key_file: str | None = None, camera: str = "arm_cam", nice: int = 0):
        self.state = SharedArmState(model.nq)
        config = {"router": router, "width": width, "height": height, "quality": quality, "rate_hz": rate_hz,
                  "key_file": key_file, "camera": camera, "nice": nice}
        self.proc = subprocess.Popen([sys.executable, "-m", "fathom.services.arm.camera", self.state.name],
                                     stdin=subprocess.PIPE)
        self.proc.stdin.write(pickle.dumps((model, config)))
        self.proc.stdin.close()  # the child reads to EOF; its stdin is closed from then on

    def wait_ready(self, timeout_s: float) -> bool:
        """Until the camera process has its renderer and Zenoh session (or gave up)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.state.buf[_READY] or self.failed:
                return bool(self.state.buf[_READY])
            time.sleep(0.05)
        return False

    def submit(self, qpos: np.ndarray, stamp: float) -> None:
        self.state.write(qpos, stamp)

    @property
    def published(self) -> int:
        return int(self.state.buf[_PUBLISHED])

    @property
    def failed(self) -> bool:
        return bool(self.state.buf[_FAILED]) or self.proc.poll() not in (None, 0)

    def stop(self, timeout_s: float = 3.0) -> None:
        """End the camera process (``published`` is final from then on)."""
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def close(self, timeout_s: float = 3.0) -> None:
        self.stop(timeout_s)
        self.state.close()

    def __del__(self):  # pragma: no cover - best effort for an unclosed camera
        try:
            if self.proc.poll() is None:
                self.proc.kill()
        except Exception:
            pass


def _run(shm_name: str) -> int:
    """The camera process: render the shared state at ``rate_hz`` and publish JPEG frames."""
    from fathom.signals import StopOnSignal

    model, cfg = pickle.loads(sys.stdin.buffer.read())
    stop = StopOnSignal().event
    try:  # below the loop: a frame can wait, a step cannot
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))  # never inherit real-time scheduling
        if os.getpriority(os.PRIO_PROCESS, 0) < int(cfg["nice"]):  # nor the loop's raised nice value
            os.setpriority(os.PRIO_PROCESS, 0, int(cfg["nice"]))
    except OSError:
        pass
    parent = os.getppid()
    state = SharedArmState(model.nq, name=shm_name)
    import mujoco

    from fathom.bus import open_session
    from fathom.wire import codec, keys
    from fathom.wire.auth import Signer, load_key
    from fathom.wire.messages import CameraFrame

    try:
        width, height = cfg["width"], cfg["height"]
        renderer = mujoco.Renderer(model, height, width)
    except Exception as exc:  # no offscreen GL here: the arm runs on without a camera
        state.buf[_FAILED] = 1.0
        print(f"fathom arm camera: disabled: offscreen rendering unavailable ({exc}); set MUJOCO_GL=egl or osmesa",
              file=sys.stderr, flush=True)
        state.close()
        return 1
    data = mujoco.MjData(model)
    signer = Signer(load_key(cfg["key_file"]))
    period = 1.0 / float(cfg["rate_hz"])
    seen, seq = 0.0, 0
    with open_session(connect=[cfg["router"]], retry_s=30.0) as session:
        pub = session.declare_publisher(keys.ARM_CAMERA)
        state.buf[_READY] = 1.0
        t_next = time.monotonic()
        while not stop.is_set() and os.getppid() == parent:
            t_next += period
            snap = state.read()
            if snap is not None and snap[0] != seen:
                seen, qpos, stamp = snap
                data.qpos[:] = qpos
                mujoco.mj_kinematics(model, data)
                renderer.update_scene(data, camera=cfg["camera"])
                jpeg = encode_jpeg(renderer.render(), cfg["quality"])
                seq += 1
                payload = codec.encode(CameraFrame(seq=seq, stamp=stamp, width=width, height=height, jpeg=jpeg))
                pub.put(payload, attachment=signer.sign(keys.ARM_CAMERA, payload, stamp))
                state.buf[_PUBLISHED] = seq
            delay = t_next - time.monotonic()
            if delay > 0:
                stop.wait(delay)
            else:
                t_next = time.monotonic()  # fell behind (a slow frame): no burst to catch up
        pub.undeclare()
    renderer.close()
    state.close()
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: python -m fathom.services.arm.camera SHM_NAME (model and settings on stdin)", file=sys.stderr)
        sys.exit(2)
    sys.exit(_run(sys.argv[1]))
