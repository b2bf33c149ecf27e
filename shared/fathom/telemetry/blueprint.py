"""The viewer layout for a fathom recording: robot side and operator side in 3-D, plots of
h_t, mode, torques and the link, and the mode log. Saved beside the merged recording as
``recording.rbl``; ``fathom view`` opens both."""

from __future__ import annotations

from pathlib import Path

from .recording import APPLICATION_ID, TIMELINE


def fathom_blueprint():
    import rerun.blueprint as rrb

    robot = rrb.Spatial3DView(name="robot side (offshore)", origin="/",
                              contents=["+ /robot/**", "+ /model/**", "+ /engine/prediction", "+ /operator/prediction"])
    operator = rrb.Spatial3DView(name="operator side (onshore)", origin="/",
                                 contents=["+ /operator/pose", "+ /operator/frames/**"])
    plots = rrb.Vertical(
        rrb.TimeSeriesView(name="h_t", origin="/operator/h"),
        rrb.TimeSeriesView(name="engine", contents=["+ /engine/mode_code", "+ /engine/phase", "+ /engine/distance_to_goal"]),
        rrb.TimeSeriesView(name="arm torques (N m)", origin="/arm/tau"),
        rrb.TimeSeriesView(name="link kbit/s", contents=["+ /link/*/kbps"]),
        rrb.TimeSeriesView(name="link state, latency (s)", contents=["+ /link/state", "+ /link/*/latency_s"]),
    )
    logs = rrb.Vertical(rrb.TextLogView(name="modes and commands", contents=["+ /engine/mode", "+ /operator/command", "+ /model/info"]),
                        rrb.Spatial2DView(name="direct-mode video", origin="/operator/camera"))
    return rrb.Blueprint(rrb.Horizontal(rrb.Vertical(robot, operator), plots, logs, column_shares=[3, 3, 2]),
                         rrb.TimePanel(timeline=TIMELINE), collapse_panels=False)


def save_blueprint(path: str | Path) -> Path:
    path = Path(path)
    fathom_blueprint().save(APPLICATION_ID, str(path))
    return path
