import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


def reference_data_dir() -> Path:
    """The public demonstration sets (pbdlib's Data02 etc.): $FATHOM_DATA_DIR, else the
    ``shared/data`` folder beside the checkout (``../shared/data``, where CI has it).
    (FATHOM_SHARED_DATA, the older name, is read too.)"""
    given = os.environ.get("FATHOM_DATA_DIR") or os.environ.get("FATHOM_SHARED_DATA")
    if given:
        return Path(given).expanduser()
    return Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = reference_data_dir()
    if not path.is_dir():
        pytest.skip(f"reference data folder not found at {path} (set FATHOM_DATA_DIR to the folder holding "
                    "pbdlib_matlab_Data02_tpgmm.npz)")
    return path
