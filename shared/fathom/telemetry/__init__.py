"""Rerun telemetry: every service logs into the run's recording.

One ``rr.RecordingStream`` per process (:class:`Telemetry`, opened by a service with
``Telemetry.for_service(service, settings)``) saves ``<run_dir>/rerun/<service>.rrd`` under
application id ``fathom`` and the run's shared recording id. Its settings are common ones
(``ServiceSettings``: ``recording_id``, ``telemetry``, ``telemetry_part_s``, ``run_start``; env
``FATHOM_RECORDING_ID`` etc., set by ``fathom up`` and compose). Without a recording id, or with
``telemetry`` false (``FATHOM_TELEMETRY=0``), the object is a no-op and nothing is written. After the run the parts
are merged into ``<run_dir>/recording.rrd`` (:func:`merge_run`); ``fathom view RUN`` opens it.

Timeline: ``run_time`` (duration, seconds since the run started, each process's wall clock
against the run's start instant, setting ``run_start``): the run's one clock, the same as the
progress lines, result.json and the bandwidth report. Rerun adds ``log_time`` to row logs.

Plotted series carry their legend name, with units and, for coded states, what each number
means (``mode: 0 hold, 1 mixed, 2 autonomous, 3 direct``; ``link: 0 up, 1 outage, 2 cut``),
and states are drawn as steps. Poses are drawn as labelled axes.

Entities (stable names; poses are Transform3D with axes, scalars are Scalars):

==============================  =========  =====================================================
entity                          logged by  what
==============================  =========  =====================================================
operator/pose                   operator   operator's tool pose in its own scene (<= 50 Hz)
operator/h/<frame>              operator   h_t, importance of each task frame (Eqs. 11-12)
operator/frames/<name>          operator   operator-side task frames (on change)
operator/command                operator   TextLog: request_autonomous / confirm / abort as sent
robot/frames/<name>             engine     frames the robot perceives (<= 2 Hz)
robot/target                    engine     pose the engine commands (<= 50 Hz)
robot/tool                      arm        measured tool pose (<= 50 Hz)
robot/scene/<body>              arm        the MJCF's bodies (arm links, ROV, valve): pose (<= 25 Hz);
                                           their geoms (primitives) logged once under each, static
operator/frames/valve/model/..  arm        the valve's geometry in the operator's valve frame (static)
arm/q/j<i>/measured             arm        joint position, rad (<= 25 Hz)
arm/q/j<i>/commanded            arm        joint positions that put the tool on the commanded pose
                                           (damped least squares, <= 5 Hz): the impedance law's pull
engine/mode                     engine     TextLog: mode on every change ("autonomous" as WARN)
engine/mode_code                engine     0 hold, 1 mixed, 2 autonomous, 3 direct
engine/phase                    engine     task progress 0..1
engine/distance_to_goal         engine     m
engine/link_up                  engine     1 while the engine hears the operator's link
engine/prediction               engine     LineStrips3D: predicted tool path (EnginePrediction)
operator/prediction             operator   LineStrips3D: the same prediction as it reached the operator
operator/camera                 operator   EncodedImage: direct mode's video as received (<= 5 Hz)
operator/arm_display            operator   transform: the tool as the coded downlink shows it onshore,
                                           at the time it shows (mixed mode, <= 10 Hz)
model/info                      engine     TextLog: model id, task, states, frames (on change)
model/<frame>                   engine     transform: that frame's pose on the robot side
model/<frame>/state<i>          engine     Ellipsoids3D: state i's position Gaussian in the frame (1 sigma)
model/product/state<i>          engine     Ellipsoids3D: product of Gaussians in the robot frames (Eqs. 4-5)
arm/tau/j<i>                    arm        joint torque command, N m (<= 50 Hz)
arm/valve_angle                 arm        rad
arm/grasped                     arm        1 while the handle is held
arm/loop/late_steps             arm        1 kHz loop: steps that ended after the next tick, so far (1 Hz)
arm/loop/max_late_ms            arm        the most a step ended after its deadline, so far
arm/loop/step_us_p99            arm        99th percentile of a step's compute time, so far
link/state                      link       the link's own state: 0 up, 1 outage (a profile's scheduled
                                           or random outage), 2 cut (through its control API) (1 Hz)
link/<uplink|downlink>/kbps     link       delivered throughput over the last second
link/<dir>/latency_s            link       mean one-way delay of what was delivered in that second
link/<dir>/queued               link       messages waiting in the shaper
link/<dir>/dropped              link       cumulative drops (all causes)
==============================  =========  =====================================================
"""

from fathom.telemetry import entities
from fathom.telemetry.merge import MERGED_NAME, RecordingError, merge_run
from fathom.telemetry.recording import NullTelemetry, Telemetry

__all__ = ["Telemetry", "NullTelemetry", "entities", "merge_run", "MERGED_NAME", "RecordingError"]
