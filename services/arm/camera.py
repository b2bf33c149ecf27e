"""ROV camera for the direct-teleoperation baseline: offscreen render -> JPEG -> ARM_CAMERA.

Rendering (~3 ms) and JPEG encoding (~2 ms) would stall the 1 kHz loop, so they run in their
own thread on their own MjData: the loop only hands over a copy of qpos (latest wins). The GL
context is created in that thread (EGL/OSMesa contexts belong to the thread that made them);
the backend is MUJOCO_GL, chosen when mujoco is first imported (``fathom arm`` sets egl).
"""

from __future__ import annotations

import io
import logging
import threading

import mujoco
import numpy as np

from fathom.wire import codec, keys
from fathom.wire.auth import Signer
from fathom.wire.messages import CameraFrame

log = logging.getLogger("fathom.arm.camera")


def encode_jpeg(rgb: np.ndarray, quality: int) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb).save(buf, format="JPEG", quality=quality)
    return buf.getvalue()


class CameraPublisher:
    def __init__(self, model, session, width: int, height: int, quality: int, camera: str = "arm_cam", signer=None):
        self._signer = signer if signer is not None else Signer(None)
        self._model = model
        self._data = mujoco.MjData(model)
        self._pub = session.declare_publisher(keys.ARM_CAMERA)
        self._size = (width, height)
        self._quality = quality
        self._camera = camera
        self._lock = threading.Lock()
        self._pending: tuple[np.ndarray, float] | None = None
        self._wake = threading.Event()
        self._stop = threading.Event()
        self.published = 0
        self.failed: str | None = None
        self._seq = 0
        self._thread = threading.Thread(target=self._run, name="arm-camera", daemon=True)
        self._thread.start()

    def submit(self, qpos: np.ndarray, stamp: float) -> None:
        """Called by the loop: the newest joint state to render (an older unrendered one is dropped)."""
        with self._lock:
            self._pending = (qpos.copy(), stamp)
        self._wake.set()

    def _run(self) -> None:
        try:
            width, height = self._size
            renderer = mujoco.Renderer(self._model, height, width)
        except Exception as exc:  # no offscreen GL here: the arm runs on without a camera
            self.failed = f"offscreen rendering unavailable ({exc}); set MUJOCO_GL=egl or osmesa"
            log.error("camera disabled: %s", self.failed)
            return
        try:
            while not self._stop.is_set():
                if not self._wake.wait(0.2):
                    continue
                self._wake.clear()
                with self._lock:
                    item, self._pending = self._pending, None
                if item is None:
                    continue
                qpos, stamp = item
                self._data.qpos[:] = qpos
                mujoco.mj_kinematics(self._model, self._data)
                renderer.update_scene(self._data, camera=self._camera)
                jpeg = encode_jpeg(renderer.render(), self._quality)
                self._seq += 1
                msg = CameraFrame(seq=self._seq, stamp=stamp, width=width, height=height, jpeg=jpeg)
                payload = codec.encode(msg)
                self._pub.put(payload, attachment=self._signer.sign(keys.ARM_CAMERA, payload, stamp))
                self.published += 1
        finally:
            renderer.close()

    def close(self) -> None:
        self._stop.set()
        self._wake.set()
        self._thread.join(2.0)
        try:
            self._pub.undeclare()
        except Exception:
            pass
