"""Registry settings: CLI > env > YAML section 'registry' > defaults."""

from __future__ import annotations

from pathlib import Path

import pytest

from fathom.config import load_settings
from fathom.services.registry.settings import RegistrySettings


def test_yaml_env_and_overrides(tmp_path, monkeypatch):
    cfg = tmp_path / "fathom.yaml"
    cfg.write_text("common: {router: tcp/127.0.0.1:9001}\n"
                   "registry: {store_dir: /data/registry, seed_from: models, allow_remote_publish: false}\n")
    for name in ("FATHOM_REGISTRY_STORE_DIR", "FATHOM_REGISTRY_SEED_FROM", "FATHOM_ROUTER"):
        monkeypatch.delenv(name, raising=False)
    s = load_settings(RegistrySettings, cfg)
    assert (s.store_dir, s.seed_from, s.allow_remote_publish, s.router) == (
        Path("/data/registry"), Path("models"), False, "tcp/127.0.0.1:9001")
    monkeypatch.setenv("FATHOM_REGISTRY_STORE_DIR", "/env/registry")
    assert load_settings(RegistrySettings, cfg).store_dir == Path("/env/registry")
    assert load_settings(RegistrySettings, cfg, store_dir="/cli/registry").store_dir == Path("/cli/registry")


def test_bad_setting_is_a_clear_error(monkeypatch):
    monkeypatch.setenv("FATHOM_REGISTRY_MAX_MODEL_BYTES", "-5")
    with pytest.raises(ValueError, match="max_model_bytes"):
        load_settings(RegistrySettings)


def test_one_model_file_bound_that_the_registry_can_carry():
    """The model file's bound, the registry's store and its messages are one number, under the
    bound of a registry reply on the wire (Zenoh drops larger messages unreassembled: a file
    under a bigger bound could be stored and never fetched)."""
    from fathom.services.registry.store import MAX_MODEL_BYTES
    from fathom.tphsmm import model_file
    from fathom.wire import keys
    from fathom.wire import registry as wire

    bound = keys.MODEL_FILE_MAX_BYTES
    assert model_file.MAX_FILE_BYTES == wire.MAX_MODEL_BYTES == MAX_MODEL_BYTES == bound
    assert RegistrySettings().max_model_bytes == bound < keys.max_bytes(keys.REGISTRY_GET)
    with pytest.raises(ValueError):
        RegistrySettings(max_model_bytes=bound + 1)
    with pytest.raises(model_file.ModelFileError, match="bound"):
        model_file.decode(bytes(bound + 1))
