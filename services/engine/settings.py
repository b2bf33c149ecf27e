"""Engine service settings: the core's parameters plus where models and links are."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field

from fathom.config import ServiceSettings, settings_config

from .config import EngineConfig


class EngineSettings(ServiceSettings, EngineConfig):
    model_config = settings_config("engine")
    section: str = Field(default="engine", exclude=True)
    router: str = Field(default="tcp/127.0.0.1:7448", description="the offshore island's router")
    task: str = Field(default="valve", description="task whose model to fetch at start")
    model_ref: str = Field(default="active", description="registry alias or version to fetch at start")
    model_file: Path | None = Field(default=None, description="a model file to start with (skips the first fetch)")
    cache_dir: Path = Field(default=Path("runs/engine-cache"), description="verified models kept on disk")
    fetch_timeout_s: float = Field(default=20.0, gt=0.0)
    fetch_retry_s: float = Field(default=3.0, gt=0.0)
    heartbeat_timeout_s: float = Field(default=1.5, gt=0.0, description="no link heartbeat for this long: outage")
