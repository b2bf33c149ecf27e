"""The shell of ``fathom demos record --console``: the operator station's page, no link and no
engine; the person's tool poses drive the MuJoCo arm of :class:`PersonDemoRecorder` in real
time, and "record" / "stop" on the page bound each demonstration."""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

import numpy as np

from .demos import PersonDemoRecorder
from .kinematics import ArmKinematics
from .service import WEB_DIR
from .web_server import PageServer
from .workspace import PoseRefused, Workspace, validate_pose

log = logging.getLogger("fathom.console.demos")


def record_with_console(recorder: PersonDemoRecorder, out: Path, *, host: str = "127.0.0.1", port: int = 8765,
                        web_dir: Path | None = None, progress=print, stop: threading.Event | None = None,
                        loop_hz: float = 500.0, view_hz: float = 30.0) -> Path | None:
    from fathom.services.demos.api import save_dataset
    from fathom.signals import StopOnSignal

    stop = stop or threading.Event()
    StopOnSignal(stop)
    workspace = Workspace()
    state = {"kin": ArmKinematics(recorder.valve), "pose": np.asarray(recorder.out.tool_pose, dtype=float), "notice": ""}
    pages = PageServer(web_dir or WEB_DIR, host, port)

    def scene_message(_cid=None) -> dict:
        kin = state["kin"]
        return {"type": "scene", "geometry": kin.geometry(), "bodies": kin.body_poses(recorder.out.q),
                "frames": {"base": kin.body_poses(recorder.out.q)["arm_base"], "valve": recorder.valve.tolist()},
                "ellipsoids": [], "pose": state["pose"].tolist(), "valve": recorder.valve.tolist(), "frame_names": ["base", "valve"],
                "workspace": {"lo": list(workspace.lo), "hi": list(workspace.hi), "centre": list(workspace.centre), "reach": workspace.reach_m},
                "demos": {"n": recorder.n, "T": recorder.T, "dt": recorder.dt}}

    pages.on_connect = scene_message
    pages.start()
    print(f"fathom demos record --console: open {pages.url} ; press record, perform the task, press stop "
          f"({recorder.n} demonstrations to {out})", flush=True)
    clock = time.monotonic
    t_demo = clock()
    next_view = 0.0
    period = 1.0 / loop_hz
    try:
        while not stop.is_set() and not recorder.done:
            now = clock()
            while True:
                try:
                    m = pages.inbox.get_nowait()
                except Exception:
                    break
                if not m.control:  # a viewer's page does not record
                    continue
                if m.body is None or m.error:
                    state["notice"] = m.error or state["notice"]
                    continue
                kind = m.body.get("type")
                if kind == "pose":
                    try:
                        pose = validate_pose(m.body.get("pose"))
                    except PoseRefused as exc:
                        state["notice"] = f"refused: {exc}"
                        continue
                    pose[:3] = workspace.clamp(pose[:3])
                    state["pose"] = pose
                elif kind == "button" and m.body.get("name") in ("record", "stop"):
                    before = len(recorder.xs)
                    state["notice"] = recorder.start() if m.body["name"] == "record" else recorder.stop()
                    progress(state["notice"])
                    if len(recorder.xs) > before and not recorder.done:  # the next valve: the page reloads its scene
                        state["kin"] = ArmKinematics(recorder.valve)
                        state["pose"] = np.asarray(recorder.out.tool_pose, dtype=float)
                        t_demo = clock()
                        pages.broadcast({"type": "reload"})
            recorder.advance(now - t_demo, state["pose"])
            if now >= next_view:
                next_view = now + 1.0 / view_hz
                out_arm = recorder.out
                pages.broadcast({
                    "type": "view", "pose": state["pose"].tolist(), "h": [], "direct": True, "streaming": True,
                    "bodies": state["kin"].body_poses(out_arm.q, out_arm.valve_angle), "ghost_bodies": None, "ghost": None,
                    "engine": {"mode": "recording" if recorder.recording else "idle", "h": [],
                               "why": f"demonstration {len(recorder.xs) + (1 if recorder.recording else 0)}/{recorder.n}: "
                                      + ("recording: perform the task, then press stop" if recorder.recording else "press record to start")},
                    "link": {"state": "not used (local recording)", "up_kbit_s": 0.0, "down_kbit_s": 0.0},
                    "console": {"publish_hz": 0.0, "states": 0, "refused": 0, "clamped": 0, "notice": state["notice"],
                                "latency_ms_median": None, "latency_ms_p95": None},
                })
            stop.wait(period)
    finally:
        pages.close()
    if not recorder.xs:
        progress("no demonstration recorded: nothing written")
        return None
    path = save_dataset(out, recorder.dataset())
    progress(f"wrote {path}: {len(recorder.xs)} demonstrations x {recorder.T} samples")
    return path
