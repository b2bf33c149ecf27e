"""The viewer layout for a fathom recording, saved beside the merged recording as
``recording.rbl`` (``fathom view`` opens both).

Left: the robot side in 3-D (the arm and the valve from the MJCF, moving with the measured
joints; tool, target and perceived frames as labelled axes; the model's states) and the
operator's virtual scene (the operator's hand and their valve). Middle: what says whether the
task is going well (valve angle and grasp; mode and link as named step lines; distance to the
goal) and the joints (measured vs commanded, one plot per joint; torques). Right: the link
(throughput, delay, drops and queue) and the mode log / direct-mode video.

Every view names its entities by exact path or a trailing ``/**`` (Rerun's only wildcard in
view contents); :data:`VIEWS` lists them, and a test checks each matches logged entities.
"""

from __future__ import annotations

from pathlib import Path

from .recording import APPLICATION_ID, TIMELINE

N_JOINTS = 6

# name -> (kind, content rules). Kinds: 3d, plot, text, image.
VIEWS: dict[str, tuple[str, list[str]]] = {
    "robot side (offshore)": ("3d", ["+ /robot/**", "+ /model/product/**", "+ /engine/prediction", "+ /operator/prediction"]),
    "operator side (onshore)": ("3d", ["+ /operator/pose", "+ /operator/frames/**"]),
    "task: valve angle (rad), grasped (0/1)": ("plot", ["+ /arm/valve_angle", "+ /arm/grasped"]),
    "mode and link (named states)": ("plot", ["+ /engine/mode_code", "+ /link/state", "+ /engine/link_up"]),
    "distance to goal (m)": ("plot", ["+ /engine/distance_to_goal"]),
    "task phase (0..1)": ("plot", ["+ /engine/phase"]),
    "h_t: frame importance (0..1)": ("plot", ["+ /operator/h/**"]),
    **{f"j{i} position (rad)": ("plot", [f"+ /arm/q/j{i}/**"]) for i in range(N_JOINTS)},
    "joint torques (N m)": ("plot", ["+ /arm/tau/**"]),
    "link throughput (kbit/s)": ("plot", ["+ /link/uplink/kbps", "+ /link/downlink/kbps"]),
    "link one-way delay (s)": ("plot", ["+ /link/uplink/latency_s", "+ /link/downlink/latency_s"]),
    "link drops (cumulative) and queue (messages)": ("plot", ["+ /link/uplink/dropped", "+ /link/downlink/dropped",
                                                             "+ /link/uplink/queued", "+ /link/downlink/queued"]),
    "modes and commands": ("text", ["+ /engine/mode", "+ /operator/command", "+ /model/info"]),
    "direct-mode video": ("image", ["+ /operator/camera"]),
}
# Views that hold something only in some runs: the video in direct mode, h_t and the model
# where a model is loaded (direct mode has none), commands when the operator sends one.
OPTIONAL_VIEWS = {"direct-mode video"}


def rule_matches(rule: str, entity: str) -> bool:
    """Whether one content rule ("+ /a/b" or "+ /a/**") includes ``entity`` ("a/b/c")."""
    path = rule.split(None, 1)[1].strip().lstrip("/")
    entity = entity.strip("/")
    if path.endswith("/**"):
        base = path[:-3]
        return entity == base or entity.startswith(base + "/")
    return entity == path


def _view(rrb, name: str):
    kind, contents = VIEWS[name]
    if kind == "3d":  # looking at the arm and the valve from above and to the side (z up, x forward)
        eye = rrb.EyeControls3D(position=[0.9, -1.7, 0.7], look_target=[1.15, 0.0, -0.2], eye_up=[0.0, 0.0, 1.0])
        return rrb.Spatial3DView(name=name, origin="/", contents=contents, eye_controls=eye)
    if kind == "text":
        return rrb.TextLogView(name=name, contents=contents)
    if kind == "image":
        return rrb.Spatial2DView(name=name, origin="/operator/camera", contents=contents)
    extra = {}
    if name.startswith("mode and link"):
        extra["axis_y"] = rrb.ScalarAxis(range=(-0.2, 3.2))
    return rrb.TimeSeriesView(name=name, contents=contents, **extra)


def fathom_blueprint():
    import rerun.blueprint as rrb

    v = lambda name: _view(rrb, name)  # noqa: E731
    scene = rrb.Vertical(v("robot side (offshore)"), v("operator side (onshore)"), row_shares=[3, 2])
    joints = rrb.Grid(*[v(f"j{i} position (rad)") for i in range(N_JOINTS)], grid_columns=2)
    plots = rrb.Vertical(
        v("task: valve angle (rad), grasped (0/1)"),
        v("mode and link (named states)"),
        rrb.Tabs(v("distance to goal (m)"), v("task phase (0..1)"), v("h_t: frame importance (0..1)")),
        rrb.Tabs(joints, v("joint torques (N m)"), name="joints"),
        row_shares=[2, 2, 2, 3],
    )
    link = rrb.Vertical(
        v("link throughput (kbit/s)"), v("link one-way delay (s)"), v("link drops (cumulative) and queue (messages)"),
        rrb.Tabs(v("modes and commands"), v("direct-mode video")),
    )
    return rrb.Blueprint(rrb.Horizontal(scene, plots, link, column_shares=[3, 3, 2]),
                         rrb.TimePanel(timeline=TIMELINE), collapse_panels=True)


def save_blueprint(path: str | Path) -> Path:
    path = Path(path)
    fathom_blueprint().save(APPLICATION_ID, str(path))
    return path
