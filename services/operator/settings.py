"""Operator service settings (YAML section ``operator``)."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field

from fathom.config import ServiceSettings, settings_config


class OperatorSettings(ServiceSettings):
    model_config = settings_config("operator")
    section: str = Field(default="operator", exclude=True)
    router: str = Field(default="tcp/127.0.0.1:7447", description="the onshore island's router")
    scenario: str = Field(default="mixed-geo", description="scenario name or file: the operator's scene and behaviour")
    task: str = Field(default="valve")
    model_ref: str = Field(default="active")
    model_file: Path | None = Field(default=None, description="use this model instead of the registry's")
    loop_hz: float = Field(default=500.0, gt=0.0)
    run_for_s: float | None = Field(default=None, gt=0.0, description="stop after this long (default: the scenario's time limit)")
    codec: Literal["raw", "deadband", "predictive"] | None = Field(
        default=None, description="coding of the operator stream (default: the scenario's link.codec)")
