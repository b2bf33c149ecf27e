"""The link's settings (section ``link``: env FATHOM_LINK_<FIELD>, the YAML section, flags)
and the check that no key would be forwarded both ways."""

from __future__ import annotations

from pathlib import Path

import zenoh
from pydantic import Field

from fathom.config import ServiceSettings, settings_config
from fathom.wire import keys

ISLANDS = ("onshore", "offshore")
# A direction leaves one island and arrives on the other.
SOURCE = {"uplink": "onshore", "downlink": "offshore"}
TARGET = {"uplink": "offshore", "downlink": "onshore"}


class LinkSettings(ServiceSettings):
    model_config = settings_config("link")
    section: str = Field(default="link", exclude=True)
    onshore: str = Field(default="tcp/127.0.0.1:7447", description="onshore island's router")
    offshore: str = Field(default="tcp/127.0.0.1:7448", description="offshore island's router")
    profile: str = Field(default="netem/lab.yaml", description="link profile (YAML)")
    uplink_keys: list[str] = Field(default_factory=lambda: list(keys.UPLINK_PUTS))
    downlink_keys: list[str] = Field(default_factory=lambda: list(keys.DOWNLINK_PUTS))
    onshore_queryables: list[str] = Field(default_factory=lambda: list(keys.ONSHORE_QUERYABLES),
                                          description="answered onshore, asked from offshore")
    offshore_queryables: list[str] = Field(default_factory=list, description="answered offshore, asked from onshore")
    query_timeout_s: float = Field(default=10.0, gt=0)
    stats_hz: float = Field(default=1.0, gt=0)
    connect_wait_s: float = Field(default=30.0, ge=0, description="how long to wait for each island's router at start")
    stats_file: Path | None = Field(default=None, description="JSON written at stop; default run_dir/link_stats.json")


def check_no_loop(settings: LinkSettings) -> None:
    """A key forwarded both ways would bounce between the islands forever."""
    up = settings.uplink_keys + settings.offshore_queryables
    down = settings.downlink_keys + settings.onshore_queryables
    for a in up:
        for b in down:
            if zenoh.KeyExpr(a).intersects(zenoh.KeyExpr(b)):
                raise ValueError(f"key expression {a!r} (uplink) overlaps {b!r} (downlink): it would loop")
    reserved = zenoh.KeyExpr(f"{keys.ROOT}/link/**")
    for k in up + down:
        if zenoh.KeyExpr(k).intersects(reserved):
            raise ValueError(f"{k!r} overlaps the link's own keys ({reserved})")
