import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """The public demonstration sets beside the checkout (../shared/data), or $FATHOM_SHARED_DATA."""
    default = Path(__file__).resolve().parents[1].parent / "shared" / "data"
    path = Path(os.environ.get("FATHOM_SHARED_DATA", default))
    if not path.is_dir():
        pytest.skip(f"reference data folder not found at {path} (set FATHOM_SHARED_DATA)")
    return path
