"""The process environment, read in one place.

Two kinds of variables are read here and nowhere else (``tests/test_layers.py`` checks it):

- :class:`Environment`: the ``FATHOM_*`` variables that are not a field of a service's settings
  (where the project lives, the pre-shared key's value, the Zenoh login, the registry user).
  A service's own settings (``FATHOM_<SECTION>_<FIELD>``, the common ``FATHOM_<FIELD>``, the
  ``FATHOM_CONFIG`` file) are :mod:`fathom.config`'s, the other settings module.
- what other programs read or set: a child process's environment (:func:`child_env`), a
  library's variable set to the project's default unless the user set it
  (:func:`library_default`: MuJoCo's ``MUJOCO_GL``, Ray's ``RAY_DEDUP_LOGS``), and whether a
  desktop is there (:func:`has_display`).

Variables are read when asked (:func:`environment`), not at import: a test or a runner sets
them for the processes it starts.
"""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


class Environment(BaseSettings):
    """``FATHOM_<FIELD>``; an empty variable counts as unset (compose passes ``${X:-}`` on)."""

    model_config = SettingsConfigDict(env_prefix="FATHOM_", extra="ignore")

    home: Path | None = Field(default=None, description="the project root (scenarios/, models/, netem/); default: the checkout")
    models_dir: Path | None = Field(default=None, description="the MJCF files; default: models/ of the project root")
    auth_key: str | None = Field(default=None, description="the link's pre-shared key itself (else a key file)")
    zenoh_credentials: str | None = Field(default=None, description="the deployment's Zenoh users file")
    zenoh_user: str | None = Field(default=None, description="this process's user in it")
    user: str | None = Field(default=None, description="who publishes to the registry (default: the login name)")
    data_dir: Path | None = Field(default=None, description="the public demonstration sets (default: shared/data beside the checkout)")
    shared_data: Path | None = Field(default=None, description="the older name of FATHOM_DATA_DIR, still read")

    @field_validator("*", mode="before")
    @classmethod
    def _empty_is_unset(cls, v):
        return None if isinstance(v, str) and not v.strip() else v


def environment() -> Environment:
    """The variables as they are now."""
    return Environment()


def child_env(extra: dict[str, str] | None = None) -> dict[str, str]:
    """The environment for a child process: this one's, with ``extra`` on top."""
    return {**os.environ, **(extra or {})}


def library_default(name: str, value: str) -> None:
    """Set a variable a library reads (``MUJOCO_GL``, ``RAY_DEDUP_LOGS``) unless it is set."""
    os.environ.setdefault(name, value)


def set_for_children(name: str, value: str) -> None:
    """Set a variable for the processes this one starts from now on (a benchmark's switch)."""
    os.environ[name] = value


def has_display() -> bool:
    """Whether a desktop viewer can open here (X11 or Wayland)."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
