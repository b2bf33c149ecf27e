from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from registry_testlib import standin_validator  # noqa: E402

from fathom.services.registry.store import Store  # noqa: E402


@pytest.fixture
def store_dir(tmp_path: Path) -> Path:
    return tmp_path / "store"


@pytest.fixture
def store(store_dir: Path):
    with Store(store_dir, standin_validator) as s:
        yield s
