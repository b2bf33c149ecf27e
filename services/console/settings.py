"""Console service settings (YAML section ``console``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field

from fathom.config import ServiceSettings, settings_config


class ConsoleSettings(ServiceSettings):
    model_config = settings_config("console")
    section: str = Field(default="console", exclude=True)
    router: str = Field(default="tcp/127.0.0.1:7447", description="the onshore island's router")
    scenario: str = Field(default="mixed-geo", description="scenario name or file: the operator's scene and state rate")
    codec: str | None = Field(default=None, description="operator stream coding (raw, deadband, predictive); default: the scenario's link.codec")
    task: str = Field(default="valve")
    model_ref: str = Field(default="active")
    model_file: Path | None = Field(default=None, description="use this model instead of the registry's")
    host: str = Field(default="127.0.0.1", description="address the page is served on (loopback: the station is local)")
    allow_remote: bool = Field(default=False, description="allow a host other than loopback (the page is then reachable from the network: token and origin checks still apply)")
    token_file: Path | None = Field(default=None, description="read the page's secret token from this file (default: a new random one at each start)")
    origins: list[str] = Field(default_factory=list, description="the page's origins as the browser sees them (scheme://host:port), e.g. behind a published container port; default: the bound address's")
    port: int = Field(default=8765, ge=0, le=65535, description="page port (0: a free one)")
    loop_hz: float = Field(default=500.0, gt=0.0)
    view_hz: float = Field(default=30.0, gt=0.0, le=120.0, description="how often the page gets the scene's state")
    page_timeout_s: float = Field(default=0.5, gt=0.0, description="page silent this long: stop the operator state stream")
    web_dir: Path | None = Field(default=None, description="the built page (default services/console/web)")
    stats_file: Path | None = Field(default=None, description="write the console's counters and latencies here on exit")
    run_for_s: float | None = Field(default=None, gt=0.0, description="stop after this long (default: no time limit)")
