"""Seeding: publish example models on start, for tasks that have no version yet.

``fathom up`` starts the registry with ``--seed-from models/`` so a fresh store already holds
the shipped example model (aliased ``active``); an existing store is never changed by seeding.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from fathom.registry.errors import InvalidModelError
from fathom.services.registry.store import PublishResult, Store


@dataclass(frozen=True)
class SeedOutcome:
    path: Path
    task: str
    result: PublishResult | None  # None: the task already had versions, nothing published


def seed_files(source: Path, glob: str) -> list[Path]:
    source = Path(source)
    if source.is_file():
        return [source]
    if source.is_dir():
        files = sorted(p for p in source.glob(glob) if p.is_file() and not p.name.startswith("."))
        if not files:
            raise FileNotFoundError(f"seed directory {source} holds no model files matching {glob!r}")
        return files
    raise FileNotFoundError(f"seed path {source} does not exist")


def seed_store(store: Store, source: Path, *, glob: str, alias: str, by: str, now: float) -> list[SeedOutcome]:
    """Publish each model file under ``source`` whose task is still empty; raise on a bad file."""
    outcomes = []
    for path in seed_files(source, glob):
        data = path.read_bytes()
        try:
            checked = store.validator(data)
        except InvalidModelError as exc:
            raise InvalidModelError(f"seed model {path}: {exc}") from None
        task = checked.metadata.get("task")
        if not task:
            raise InvalidModelError(f"seed model {path}: the file names no task")
        if store.versions(task):
            outcomes.append(SeedOutcome(path, task, None))
            continue
        result = store.publish(data, task=task, alias=alias, by=by, now=now, note=f"seeded from {path.name}")
        outcomes.append(SeedOutcome(path, task, result))
    return outcomes
