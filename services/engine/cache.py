"""The engine's model cache: verified model files on disk, so a restart during an outage works.

Files are named by their full sha256 model id and written atomically; a file whose bytes do not
hash to its name, or that does not validate, is ignored (and reported), never loaded.
"""

from __future__ import annotations

import hashlib
import logging
import os
from pathlib import Path

from fathom.tphsmm import TPHSMM, ModelFileError

log = logging.getLogger("fathom.engine")


class ModelCache:
    def __init__(self, directory: Path):
        self.dir = Path(directory)
        self.dir.mkdir(parents=True, exist_ok=True)

    def put(self, data: bytes) -> TPHSMM:
        model = TPHSMM.from_bytes(data)  # validates; raises ModelFileError
        path = self.dir / f"{model.model_id}.tphsmm"
        if not path.exists():
            tmp = path.with_suffix(".tmp")
            with open(tmp, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            tmp.replace(path)
        (self.dir / f"latest-{model.task}").write_text(model.model_id)
        return model

    def get(self, model_id_prefix: str) -> TPHSMM | None:
        for path in sorted(self.dir.glob(f"{model_id_prefix}*.tphsmm")):
            model = self._load(path)
            if model is not None:
                return model
        return None

    def latest(self, task: str) -> TPHSMM | None:
        marker = self.dir / f"latest-{task}"
        if not marker.exists():
            return None
        return self.get(marker.read_text().strip())

    def _load(self, path: Path) -> TPHSMM | None:
        data = path.read_bytes()
        if hashlib.sha256(data).hexdigest() != path.stem:
            log.error("model cache: %s does not hash to its name; ignored", path)
            return None
        try:
            return TPHSMM.from_bytes(data)
        except ModelFileError as exc:
            log.error("model cache: %s is invalid (%s); ignored", path, exc)
            return None
