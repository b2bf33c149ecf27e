"""Settings of the registry (YAML section ``registry``, env ``FATHOM_REGISTRY_<FIELD>``)."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field

from fathom.config import ServiceSettings, settings_config
from fathom.wire import keys


class RegistrySettings(ServiceSettings):
    model_config = settings_config("registry")
    section: str = Field(default="registry", exclude=True)

    store_dir: Path = Field(default=Path("var/registry"), description="the store: registry.db + blobs/")
    seed_from: Path | None = Field(
        default=None,
        description="model file, or directory of model files, published on start for every task that has no version yet",
    )
    seed_glob: str = Field(default="*.tphsmm", description="which files of a seed directory are model files")
    seed_alias: str = Field(default="active", description="alias given to a seeded model")
    publisher: str = Field(default="fathom-registry", description="'published by' recorded for seeded models")
    allow_remote_publish: bool = Field(default=True, description="accept publish queries over Zenoh")
    auth_max_age_s: float = Field(default=30.0, gt=0, description="oldest signed request accepted (s)")
    max_model_bytes: int = Field(default=keys.MODEL_FILE_MAX_BYTES, gt=0, le=keys.MODEL_FILE_MAX_BYTES,
                                 description="largest model file accepted (at most what a registry reply carries)")
