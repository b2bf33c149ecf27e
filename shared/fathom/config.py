"""One source of truth for configuration: pydantic settings from CLI, env and YAML.

Every service (and ``fathom up``, compose and the tests) builds its settings with
:func:`load_settings`. Precedence, highest first: explicit overrides (CLI flags), environment
variables (``FATHOM_<SECTION>_<FIELD>``, e.g. ``FATHOM_LINK_PROFILE``; common fields as
``FATHOM_<FIELD>``), the section of the YAML file named by ``--config`` or ``FATHOM_CONFIG``,
then defaults. A YAML file holds one top-level mapping per section (``link:``, ``engine:``...)
plus ``common:`` for the fields every service shares.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, TypeVar

from pydantic import Field, ValidationError, field_validator
from pydantic_settings import BaseSettings, PydanticBaseSettingsSource, SettingsConfigDict

from fathom.yamlio import read_mapping

S = TypeVar("S", bound="ServiceSettings")


# The sections a config file may hold: ``common`` plus one per service's settings class.
SECTIONS = ("common", "registry", "link", "arm", "engine", "operator", "ros2")


def _reject_unknown(path: Path, section: str, part: dict, fields: list[str]) -> None:
    """A misspelt key would otherwise be ignored silently (and its default used)."""
    import difflib

    for key in part:
        if key not in fields:
            close = difflib.get_close_matches(str(key), fields, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else f" (known: {', '.join(sorted(fields))})"
            raise ValueError(f"config file {path}: unknown key '{key}' in section '{section}'{hint}")


class _YamlSection(PydanticBaseSettingsSource):
    """Settings source: ``common:`` merged with one named section of a YAML file."""

    def __init__(self, settings_cls: type[BaseSettings], path: Path | None, section: str):
        super().__init__(settings_cls)
        self._data: dict[str, Any] = {}
        if path is None:
            return
        try:
            doc = read_mapping(path, "config file", expected="a mapping of sections", empty_ok=True)
        except FileNotFoundError:
            raise ValueError(f"config file not found: {path}") from None
        unknown = sorted(set(doc) - set(SECTIONS))
        if unknown:
            raise ValueError(f"config file {path}: unknown section(s) {', '.join(map(repr, unknown))} "
                             f"(known: {', '.join(SECTIONS)})")
        for name in ("common", section):
            part = doc.get(name) or {}
            if not isinstance(part, dict):
                raise ValueError(f"config file {path}: section '{name}' must be a mapping")
            fields = ServiceSettings.model_fields if name == "common" else settings_cls.model_fields
            _reject_unknown(path, name, part, [f for f in fields if f != "section"])
            self._data.update(part)

    def get_field_value(self, field, field_name):  # pragma: no cover - unused by pydantic here
        return self._data.get(field_name), field_name, False

    def __call__(self) -> dict[str, Any]:
        return {k: v for k, v in self._data.items() if k in self.settings_cls.model_fields}


class _CommonEnv(PydanticBaseSettingsSource):
    """``FATHOM_<FIELD>`` for the fields declared on :class:`ServiceSettings` itself."""

    def get_field_value(self, field, field_name):  # pragma: no cover
        return None, field_name, False

    def __call__(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for name in ServiceSettings.model_fields:
            value = os.environ.get(f"FATHOM_{name.upper()}")
            if value is not None:
                out[name] = value
        return out


class ServiceSettings(BaseSettings):
    """Fields every service shares. Subclasses set ``section`` and their own fields."""

    model_config = SettingsConfigDict(extra="ignore", validate_default=True)

    section: str = Field(default="common", exclude=True)
    router: str = Field(default="tcp/127.0.0.1:7447", description="Zenoh router endpoint of this service's island")
    auth_key_file: Path | None = Field(default=None, description="file holding the link's pre-shared key")
    insecure_dev: bool = Field(default=False, description="allow running without a pre-shared key (development only)")
    seed: int = Field(default=0, description="seed for every random choice the service makes")
    run_dir: Path = Field(default=Path("runs/current"), description="where the service writes its outputs")
    recording_id: str | None = Field(default=None, description="shared Rerun recording id for the run")
    telemetry: bool = Field(default=True, description="record into the run's Rerun recording (given a run folder and a recording id); false: nothing is recorded")
    telemetry_part_s: float = Field(default=30.0, ge=0.0, description="seconds of recording per part file (0: one part per process): a part's metadata stays in memory until it is closed")
    run_start: float | None = Field(default=None, gt=0.0, description="the run's start instant (epoch s), the recording's time zero; None: the first process of the run writes it into the run folder")
    stop_timeout_s: float = Field(default=10.0, gt=0.0, description="a stop signal ends the process within this long: one still closing then writes where each thread was to stderr and exits")
    log_level: str = Field(default="INFO")

    @field_validator("run_start", "recording_id", mode="before")
    @classmethod
    def _empty_is_unset(cls, v):
        # compose passes an unset variable on as an empty one (FATHOM_RUN_START: ${FATHOM_RUN_START:-})
        return None if isinstance(v, str) and not v.strip() else v

    @classmethod
    def settings_customise_sources(
        cls,
        settings_cls,
        init_settings,
        env_settings,
        dotenv_settings,
        file_secret_settings,
    ):
        path = os.environ.get("FATHOM_CONFIG")
        section = cls.model_fields["section"].default
        return (
            init_settings,
            env_settings,
            _CommonEnv(settings_cls),
            _YamlSection(settings_cls, Path(path) if path else None, section),
        )


def settings_config(section: str) -> SettingsConfigDict:
    """The model_config a service's settings class uses: env prefix ``FATHOM_<SECTION>_``."""
    return SettingsConfigDict(env_prefix=f"FATHOM_{section.upper()}_", extra="ignore", validate_default=True)


def load_settings(cls: type[S], config_file: str | Path | None = None, **overrides: Any) -> S:
    """Build ``cls`` from overrides > env > YAML section > defaults; clear errors on bad input.

    ``overrides`` whose value is ``None`` are ignored, so argparse namespaces pass through.
    """
    clean = {k: v for k, v in overrides.items() if v is not None}
    old = os.environ.get("FATHOM_CONFIG")
    try:
        if config_file is not None:
            os.environ["FATHOM_CONFIG"] = str(config_file)
        return cls(**clean)
    except ValidationError as exc:
        problems = "; ".join(
            f"{'.'.join(str(p) for p in e['loc']) or '<root>'}: {e['msg']}" for e in exc.errors()
        )
        raise ValueError(f"invalid {cls.__name__}: {problems}") from None
    finally:
        if config_file is not None:
            if old is None:
                os.environ.pop("FATHOM_CONFIG", None)
            else:
                os.environ["FATHOM_CONFIG"] = old
