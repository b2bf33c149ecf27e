"""What fathom logs, under which entity path: one function per message or object.

Each function takes the process's telemetry (:class:`~fathom.telemetry.recording.Telemetry`,
or the no-op :class:`~fathom.telemetry.recording.NullTelemetry`) and a fathom object, rate
limits itself where the caller runs a hot loop, and converts. Entity paths are listed in the
package docstring (:mod:`fathom.telemetry`); keep them stable, tests and the viewer rely on them.
"""

from __future__ import annotations

import numpy as np

from .recording import NullTelemetry

# Rate caps for hot loops (Hz): the arm steps at 1 kHz, the engine at 100-500 Hz.
ARM_HZ = 50.0
TARGET_HZ = 50.0
OPERATOR_HZ = 50.0
FRAMES_HZ = 2.0  # perceived frames arrive ~10 Hz with noise: a slower view is enough
MODEL_HZ = 1.0  # the product Gaussians move with the perceived frames
CAMERA_HZ = 5.0  # video reaches the operator at 25 fps; a few frames a second show what it saw

MODE_CODES = {"hold": 0, "mixed": 1, "autonomous": 2, "direct": 3}
LINK_STATE_CODES = {"up": 0, "outage": 1, "cut": 2}
SIGMA_SCALE = 1.0  # ellipsoid half axes in standard deviations


MODE_LEGEND = "mode: " + ", ".join(f"{v} {k}" for k, v in MODE_CODES.items())
LINK_LEGEND = "link: " + ", ".join(f"{v} {k}" for k, v in LINK_STATE_CODES.items())
JOINT_COLOURS = [[228, 26, 28], [55, 126, 184], [77, 175, 74], [152, 78, 163], [255, 127, 0], [166, 86, 40]]


def style(tel: NullTelemetry, entity: str, name: str, colour=None, step: bool = False, width: float | None = None) -> None:
    """How a plotted series looks (static, once per process): its legend name (units and, for
    coded states, what each number means), colour, and steps for states (no ramps between)."""
    if not tel.once(f"style:{entity}"):
        return
    import rerun as rr

    kw = {"names": name}
    if colour is not None:
        kw["colors"] = [colour]
    if step:
        kw["interpolation_mode"] = "StepAfter"
    if width is not None:
        kw["widths"] = width
    tel.log(entity, rr.SeriesLines(**kw), static=True)


def mode_code(mode: str) -> int:
    """Engine mode as a number for plots (-1 for a mode this table does not know)."""
    return MODE_CODES.get(mode, -1)


# ---------------------------------------------------------------------- operator side
def operator_state(tel: NullTelemetry, msg, frame_names) -> None:
    """``operator/pose`` (transform) and ``operator/h/<frame>`` from an OperatorState."""
    if not tel.due("operator/state", OPERATOR_HZ):
        return
    t = tel.now()
    tel.pose("operator/pose", msg.pose, t=t, label="operator hand")
    if msg.h:
        names = list(frame_names) if frame_names is not None else [f"f{j}" for j in range(len(msg.h))]
        for name in names:
            style(tel, f"operator/h/{name}", f"h {name}")
        tel.scalars("operator/h", names, msg.h, t=t)


def frames(tel: NullTelemetry, side: str, names, poses, t: float | None = None) -> None:
    """``<side>/frames/<name>`` transforms (side: "operator" or "robot")."""
    if side not in ("operator", "robot"):
        raise ValueError(f"frame side must be 'operator' or 'robot', got {side!r}")
    if not tel.enabled:
        return
    t = tel.now() if t is None else t
    for name, pose in zip(names, poses):
        tel.pose(f"{side}/frames/{name}", pose, t=t, axis_length=0.15, label=f"{name} frame ({side})")


# ---------------------------------------------------------------------- engine
REACH_CODES = {"unknown": -1, "reachable": 0, "near_limit": 1, "unreachable": 2}


def engine_reason(tel: NullTelemetry, reason: str, text: str, reach: str, world_pose=None, t: float | None = None) -> None:
    """``engine/reason`` (the engine's own words, on a change: WARN where the task is out of
    reach or the scene unusable), ``engine/reach_code`` (-1 unknown, 0 reachable, 1 near a
    limit, 2 unreachable) and, where unreachable, ``robot/unreachable_pose``: the key pose the
    arm cannot take (world frame), drawn as red axes with the engine's words beside it."""
    if not tel.enabled:
        return
    import rerun as rr

    level = "WARN" if reason in ("unreachable", "bad_scene") or reach == "near_limit" else "INFO"
    tel.text("engine/reason", f"[{reason}] {text}", level=level, t=t)
    tel.scalar("engine/reach_code", REACH_CODES.get(reach, -1), t=t)
    if reach == "unreachable" and world_pose is not None:
        tel.pose("robot/unreachable_pose", world_pose, t=t, axis_length=0.12, label="unreachable")
        tel.log("robot/unreachable_pose/mark", rr.Points3D([[0.0, 0.0, 0.0]], radii=0.02, colors=[230, 30, 30],
                                                             labels=[text[:80]]), t=t)
    else:
        tel.log("robot/unreachable_pose/mark", rr.Clear(recursive=False), t=t)


def status_reason(tel: NullTelemetry, msg, last: tuple | None, base_pose=None) -> tuple:
    """An ``EngineStatus``'s reason and reach, logged when they change (:func:`engine_reason`;
    ``base_pose``: the arm's base in the world, to draw ``reach_pose``). Returns what was
    said, for the next call."""
    said = (msg.reason, msg.reason_text, msg.reach)
    if not tel.enabled or said == last:
        return said
    world = None
    if msg.reach_pose is not None and base_pose is not None:
        from fathom.tphsmm import quaternion as quat

        world = quat.pose_compose(np.asarray(base_pose, dtype=float), np.asarray(msg.reach_pose, dtype=float))
    engine_reason(tel, msg.reason, msg.reason_text, msg.reach, world, t=tel.now())
    return said


def engine_status(tel: NullTelemetry, msg, last_mode: str | None) -> str:
    """``engine/mode`` (text on a change), ``engine/mode_code``, ``engine/phase``,
    ``engine/distance_to_goal``, ``engine/link_up``. Returns the mode, for the next call."""
    if not tel.enabled:
        return msg.mode
    t = tel.now()
    style(tel, "engine/mode_code", MODE_LEGEND, [120, 60, 200], step=True, width=2.5)
    style(tel, "engine/link_up", "engine hears the operator (1 yes)", [120, 120, 120], step=True)
    style(tel, "engine/phase", "task phase (0..1)", [31, 119, 180])
    style(tel, "engine/distance_to_goal", "tool to goal (m)", [255, 127, 14])
    if msg.mode != last_mode:
        level = "WARN" if msg.mode == "autonomous" else "INFO"
        tel.text("engine/mode", f"{msg.mode} (link {msg.link_health})", level=level, t=t)
    tel.scalar("engine/mode_code", mode_code(msg.mode), t=t)
    tel.scalar("engine/phase", msg.phase, t=t)
    tel.scalar("engine/distance_to_goal", msg.distance_to_goal, t=t)
    tel.scalar("engine/link_up", 1.0 if msg.link_up else 0.0, t=t)
    return msg.mode


def engine_prediction(tel: NullTelemetry, msg, entity: str = "engine/prediction") -> None:
    """``engine/prediction`` (as sent; ``operator/prediction``: as it reached the operator's
    display, a link delay later): the predicted tool path as one line strip."""
    if not tel.enabled or not msg.poses:
        return
    import rerun as rr

    points = np.asarray(msg.poses, dtype=float)[:, :3]
    color = [255, 160, 0] if entity.startswith("engine") else [0, 170, 255]
    tel.log(entity, rr.LineStrips3D([points], radii=0.004, colors=color))


def camera_frame(tel: NullTelemetry, msg, entity: str = "operator/camera") -> None:
    """``operator/camera``: the JPEG the direct-mode operator watches (<= CAMERA_HZ)."""
    if not tel.due(entity, CAMERA_HZ):
        return
    import rerun as rr

    tel.log(entity, rr.EncodedImage(contents=bytes(msg.jpeg), media_type="image/jpeg"))


def arm_target(tel: NullTelemetry, msg) -> None:
    """``robot/target``: the pose the engine asks of the arm (<= TARGET_HZ)."""
    if tel.due("robot/target", TARGET_HZ):
        tel.pose("robot/target", msg.pose, axis_length=0.06, label="target (commanded)")


# ---------------------------------------------------------------------- arm
def arm_state(tel: NullTelemetry, msg) -> None:
    """``robot/tool``, ``arm/tau/j<i>``, ``arm/valve_angle`` (rad), ``arm/grasped`` (<= ARM_HZ)."""
    if not tel.due("arm/state", ARM_HZ):
        return
    t = tel.now()
    if tel.once("style:arm"):
        style(tel, "arm/valve_angle", "valve angle (rad)", [200, 30, 30], width=2.0)
        style(tel, "arm/grasped", "grasped (1 yes)", [30, 160, 30], step=True)
        for i in range(len(msg.tau)):
            c = JOINT_COLOURS[i % len(JOINT_COLOURS)]
            style(tel, f"arm/tau/j{i}", f"j{i} torque (N m)", c)
            style(tel, f"arm/q/j{i}/measured", f"j{i} measured (rad)", c, width=2.0)
            style(tel, f"arm/q/j{i}/commanded", f"j{i} commanded (rad)", [min(255, v + 90) for v in c], step=True)
    tel.pose("robot/tool", msg.tool_pose, t=t, axis_length=0.08, label="tool (measured)")
    tel.scalars("arm/tau", [f"j{i}" for i in range(len(msg.tau))], msg.tau, t=t)
    tel.scalar("arm/valve_angle", msg.valve_angle, t=t)
    tel.scalar("arm/grasped", 1.0 if msg.grasped else 0.0, t=t)


def arm_display(tel: NullTelemetry, stamp: float, pose) -> None:
    """``operator/arm_display``: the tool as the operator's side shows it from the coded
    downlink, at the time it shows (the arm's stamp), beside ``robot/tool`` (the measured one)."""
    tel.pose("operator/arm_display", pose, t=stamp - getattr(tel, "start_time", 0.0), axis_length=0.06,
             label="tool (as displayed onshore)")


def arm_loop(tel: NullTelemetry, msg) -> None:
    """``arm/loop/late_steps``, ``arm/loop/max_late_ms``, ``arm/loop/step_us_p99`` (ArmLoopTiming, 1 Hz)."""
    t = tel.now()
    tel.scalar("arm/loop/late_steps", float(msg.late_steps), t=t)
    tel.scalar("arm/loop/max_late_ms", msg.max_late_ms, t=t)
    tel.scalar("arm/loop/step_us_p99", msg.step_us_p99, t=t)


# ---------------------------------------------------------------------- model
def _ellipsoids(rr, mus: np.ndarray, sigmas: np.ndarray):
    """Ellipsoids3D for position Gaussians: eigen-axes of each 3x3 covariance."""
    from scipy.spatial.transform import Rotation

    half, quats = [], []
    for sigma in sigmas:
        w, V = np.linalg.eigh(0.5 * (sigma + sigma.T))
        if np.linalg.det(V) < 0:
            V[:, 0] = -V[:, 0]  # a proper rotation
        half.append(SIGMA_SCALE * np.sqrt(np.clip(w, 0.0, None)))
        quats.append(Rotation.from_matrix(V).as_quat())  # x, y, z, w as Rerun wants
    return np.asarray(half), np.asarray(quats)


def model_gaussians(tel: NullTelemetry, model, names=None, poses=None, t: float | None = None,
                    local: bool = True) -> None:
    """The learned states as ellipsoids (position block, 1 sigma).

    ``model/<frame>/state<i>``: each frame's local Gaussians, under ``model/<frame>``, whose
    transform is that frame's pose on the robot side (so they sit where the robot sees the
    frame). With ``names``/``poses`` of the robot frames also ``model/product/state<i>``: the
    product of Gaussians in those frames (Eqs. 4-5), in world coordinates.
    """
    if not tel.enabled or model is None:
        return
    import rerun as rr

    from fathom.tphsmm import Frame

    t = tel.now() if t is None else t
    frame_names = list(model.metadata["frame_names"])
    K = model.means_.shape[0]
    lookup = {} if names is None else dict(zip(names, poses))
    for j, fname in enumerate(frame_names):
        if fname in lookup:
            tel.pose(f"model/{fname}", lookup[fname], t=t, axis_length=0.05)
        if not local:
            continue
        half, quats = _ellipsoids(rr, model.means_[:, j, :3], model.covariances_[:, j, :3, :3])
        for k in range(K):
            tel.log(f"model/{fname}/state{k}", rr.Ellipsoids3D(
                centers=[model.means_[k, j, :3]], half_sizes=[half[k]], quaternions=[quats[k]],
                class_ids=[k], labels=[f"{fname} s{k}"], show_labels=False), t=t)
    if all(n in lookup for n in frame_names):
        fs = [Frame.from_pose(np.asarray(lookup[n], dtype=float)) for n in frame_names]
        mu, sigma = model.gaussians_in(fs)
        half, quats = _ellipsoids(rr, mu[:, :3], sigma[:, :3, :3])
        for k in range(K):
            tel.log(f"model/product/state{k}", rr.Ellipsoids3D(
                centers=[mu[k, :3]], half_sizes=[half[k]], quaternions=[quats[k]], class_ids=[k],
                labels=[f"s{k}"]), t=t)


class ModelView:
    """The robot side's scene for the engine: ``robot/frames/<name>`` (<= FRAMES_HZ) and the
    model's ellipsoids, logged whole when the model changes and re-placed when the perceived
    frames move (<= MODEL_HZ). Call :meth:`model` every loop (an identity check when unchanged)
    and :meth:`frames` with each PerceivedFrames."""

    def __init__(self, tel: NullTelemetry):
        self.tel = tel
        self._model = None
        self._frames: tuple[list, list] | None = None

    def model(self, model) -> None:
        tel = self.tel
        if not tel.enabled or model is None or model is self._model:
            return
        self._model = model
        tel.text("model/info", f"model {model.model_id[:16]} ({model.metadata.get('task')}, "
                               f"{model.means_.shape[0]} states, frames {model.metadata['frame_names']})")
        names, poses = self._frames if self._frames is not None else (None, None)
        model_gaussians(tel, model, names, poses, local=True)

    def frames(self, names, poses) -> None:
        tel = self.tel
        if not tel.enabled:
            return
        self._frames = (list(names), [list(p) for p in poses])
        if tel.due("robot/frames", FRAMES_HZ):
            frames(tel, "robot", names, poses)
        if self._model is not None and tel.due("model", MODEL_HZ):
            model_gaussians(tel, self._model, *self._frames, local=False)

    def update(self, model, names=None, poses=None) -> None:
        """Both at once (frames first, so a new model is placed at once)."""
        if names is not None:
            self.frames(names, poses)
        self.model(model)


# ---------------------------------------------------------------------- link
class LinkView:
    """Turns the link's cumulative 1 Hz stats bodies (services/link/accounting.py) into rates.

    ``link/state`` (0 up, 1 outage, 2 cut) and per direction ``link/<dir>/kbps`` (delivered
    bytes over the last interval), ``link/<dir>/latency_s`` (mean one-way delay of what was
    delivered in the interval; no sample while nothing arrives), ``link/<dir>/queued`` and
    ``link/<dir>/dropped`` (cumulative messages).
    """

    _WINDOW = 20_000  # the accounting keeps this many recent delays per key (its _SAMPLES)

    def __init__(self, tel: NullTelemetry):
        self.tel = tel
        self._prev: dict[str, tuple[float, float]] = {}
        self._lat_prev: dict[tuple[str, str], tuple[int, float]] = {}

    def update(self, body: dict) -> None:
        tel = self.tel
        if not tel.enabled:
            return
        t = tel.now()
        if tel.once("style:link"):
            style(tel, "link/state", LINK_LEGEND, [214, 39, 40], step=True, width=2.5)
            for direction, c in (("uplink", [31, 119, 180]), ("downlink", [255, 127, 14])):
                style(tel, f"link/{direction}/kbps", f"{direction} kbit/s", c)
                style(tel, f"link/{direction}/latency_s", f"{direction} one-way delay (s)", c)
                style(tel, f"link/{direction}/dropped", f"{direction} dropped (messages, cumulative)", c, step=True)
                style(tel, f"link/{direction}/queued", f"{direction} queued (messages)", [min(255, v + 80) for v in c], step=True)
        tel.scalar("link/state", LINK_STATE_CODES.get(body.get("state", "up"), -1), t=t)
        elapsed = float(body.get("elapsed_s", 0.0))
        for direction, d in (body.get("directions") or {}).items():
            totals = d.get("totals", {})
            sent = float(totals.get("delivered", {}).get("bytes", 0.0))
            last = self._prev.get(direction)
            if last is not None and elapsed > last[0]:
                tel.scalar(f"link/{direction}/kbps", 8e-3 * (sent - last[1]) / (elapsed - last[0]), t=t)
            self._prev[direction] = (elapsed, sent)
            n_new, total = 0, 0.0
            for key, ks in (d.get("keys") or {}).items():
                lat = ks.get("latency_ms") or {}
                n = int(lat.get("n", 0))
                s = float(lat.get("mean", 0.0)) * n
                n0, s0 = self._lat_prev.get((direction, key), (0, 0.0))
                if n > n0 and n < self._WINDOW:  # a full window no longer gives exact sums
                    n_new += n - n0
                    total += s - s0
                self._lat_prev[(direction, key)] = (n, s)
            if n_new:
                tel.scalar(f"link/{direction}/latency_s", 1e-3 * total / n_new, t=t)
            dropped = sum(v.get("messages", 0) for v in totals.get("dropped", {}).values())
            tel.scalar(f"link/{direction}/queued", float(d.get("queued", 0)), t=t)
            tel.scalar(f"link/{direction}/dropped", float(dropped), t=t)
