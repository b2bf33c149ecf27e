"""Settings of the arm service (YAML section ``arm``, env ``FATHOM_ARM_<FIELD>``, CLI flags).

Every ArmConfig field (valve pose, buoyancy, compliance, limits, grasp, perception noise) is a
setting too; these are the shell's own: rates, clocking, camera.
"""

from __future__ import annotations

from pathlib import Path

from pydantic import Field

from fathom.config import ServiceSettings, settings_config
from fathom.scenario import DownlinkPlan

from .config import ArmConfig


class ArmSettings(ServiceSettings, ArmConfig):
    model_config = settings_config("arm")
    section: str = Field(default="arm", exclude=True)

    router: str = Field(default="tcp/127.0.0.1:7448", description="the offshore island's Zenoh router")
    connect_wait_s: float = Field(default=30.0, ge=0.0, description="how long to wait for the router at start")
    state_rate_hz: float = Field(default=200.0, gt=0.0, le=1000.0, description="ARM_STATE publish rate")
    frames_rate_hz: float = Field(default=10.0, gt=0.0, le=1000.0, description="ARM_FRAMES (perceived frames) rate")
    state_down_rate_hz: float = Field(default=5.0, ge=0.0, le=100.0, description="ARM_STATE_DOWN rate for the downlink (0: off)")
    state_down_coding: DownlinkPlan | None = Field(default=None, description="mixed mode: the tool pose also goes down as a coded stream (the scenario's link.downlink, JSON); None: the full state only")
    camera_rate_hz: float = Field(default=0.0, ge=0.0, le=60.0, description="ARM_CAMERA JPEG rate (0: off; direct-teleop baseline)")
    camera_width: int = Field(default=320, gt=0, le=1920)
    camera_height: int = Field(default=240, gt=0, le=1080)
    camera_quality: int = Field(default=70, ge=10, le=95)
    headless: bool = Field(default=False, description="free-running on a virtual clock instead of the 1 kHz wall-clock loop")
    time_scale: float = Field(default=0.0, ge=0.0, description="headless only: pace at this multiple of real time (0: as fast as possible)")
    duration_s: float | None = Field(default=None, gt=0.0, description="stop after this much (loop) time; None: until signalled")
    spin_us: float = Field(default=0.0, ge=0.0, le=1000.0, description="real time: spin this long before each tick instead of sleeping (sharper ticks, burns CPU)")
    rt_priority: int = Field(default=10, ge=0, le=99, description="real time: run the loop thread under SCHED_FIFO at this priority where permitted (0: never)")
    loop_nice: int = Field(default=-10, ge=-20, le=0, description="real time: the loop thread's nice value when SCHED_FIFO is not permitted (0: leave it)")
    max_catchup_steps: int = Field(default=20, ge=1, description="late by more steps than this: skip ahead instead of catching up")
    state_file: Path | None = Field(default=None, description="the simulated world's state (arm, valve, grasp): resumed from at start if present, written while running, so a restarted arm process finds the world where it was")
    state_file_hz: float = Field(default=10.0, gt=0.0, le=100.0, description="how often the state file is rewritten")
    stats_interval_s: float = Field(default=10.0, gt=0.0, description="period of the loop-timing log line")
