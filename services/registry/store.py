"""The registry's store: versioned model files on local disk.

Layout of a store directory::

    registry.db              SQLite (WAL) metadata: versions, aliases, alias history
    blobs/<ab>/<sha256>      model file bytes, content-addressed (ab = first two hex digits)
    .lock                    flock: publishers hold it shared, recovery holds it exclusive

Durability rests on the order of writes. A publish first makes the blob durable (temp file
in the blob's own directory, fsync, rename, fsync the directory), and only then inserts the
version row in one SQLite transaction (synchronous=FULL). A process killed at any point leaves
either nothing, or a temp file / a blob without a row, both of which recovery removes at the
next open; it can never leave a row without its blob. Version rows are immutable (SQLite
triggers refuse UPDATE and DELETE), so numbers per task are strictly monotonic: 1, 2, 3...

The core is pure in the project's sense: no Zenoh, no wall clock (``now`` is an argument of
every call that records a time), no environment lookups (``by`` is always given).
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import re
import sqlite3
import tempfile
import threading
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fathom.registry.errors import (
    BadRequestError,
    CorruptBlobError,
    InvalidModelError,
    NotFoundError,
    RegistryError,
)
from fathom.services.registry.validate import Validator, tphsmm_validator
from fathom.wire import keys

DB_NAME = "registry.db"
BLOB_DIR = "blobs"
LOCK_NAME = ".lock"
TEMP_PREFIX = ".tmp-"
LATEST = "latest"  # implicit alias: the highest version of a task
MAX_MODEL_BYTES = keys.MODEL_FILE_MAX_BYTES  # what a registry reply can carry
SCHEMA_VERSION = 1
MODEL_ID_HEX = 16  # the short id the operator announces: first 8 bytes of the sha256

_TASK_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")
_ALIAS_RE = re.compile(r"^[a-z][a-z0-9_-]{0,31}$")
_VERSION_RE = re.compile(r"^v?([0-9]{1,9})$")
_HEX_RE = re.compile(r"^[0-9a-f]{16,64}$")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS versions (
    task            TEXT    NOT NULL,
    version         INTEGER NOT NULL CHECK (version >= 1),
    sha256          TEXT    NOT NULL CHECK (length(sha256) = 64),
    size            INTEGER NOT NULL,
    published_at    REAL    NOT NULL,
    published_by    TEXT    NOT NULL,
    dataset_hash    TEXT,
    hyperparameters TEXT    NOT NULL,
    metadata        TEXT    NOT NULL,
    note            TEXT,
    PRIMARY KEY (task, version),
    UNIQUE (task, sha256)
);
CREATE INDEX IF NOT EXISTS versions_by_sha ON versions (sha256);
CREATE TRIGGER IF NOT EXISTS versions_no_update BEFORE UPDATE ON versions
    BEGIN SELECT RAISE(ABORT, 'model versions are immutable'); END;
CREATE TRIGGER IF NOT EXISTS versions_no_delete BEFORE DELETE ON versions
    BEGIN SELECT RAISE(ABORT, 'model versions are immutable'); END;
CREATE TABLE IF NOT EXISTS aliases (
    task       TEXT    NOT NULL,
    alias      TEXT    NOT NULL,
    version    INTEGER NOT NULL,
    updated_at REAL    NOT NULL,
    updated_by TEXT    NOT NULL,
    PRIMARY KEY (task, alias),
    FOREIGN KEY (task, version) REFERENCES versions (task, version)
);
CREATE TABLE IF NOT EXISTS alias_log (
    id      INTEGER PRIMARY KEY AUTOINCREMENT,
    task    TEXT    NOT NULL,
    alias   TEXT    NOT NULL,
    version INTEGER NOT NULL,
    at      REAL    NOT NULL,
    by      TEXT    NOT NULL
);
"""


@dataclass(frozen=True)
class VersionInfo:
    """One immutable published version of a task's model, with its lineage."""

    task: str
    version: int
    sha256: str
    size: int
    published_at: float
    published_by: str
    dataset_hash: str | None
    hyperparameters: Mapping[str, Any]
    metadata: Mapping[str, Any]
    note: str | None = None
    aliases: tuple[str, ...] = ()

    @property
    def model_id(self) -> str:
        """Short id used on the wire (OperatorState.model_id): first 8 bytes of the sha256."""
        return self.sha256[:MODEL_ID_HEX]


@dataclass(frozen=True)
class PublishResult:
    info: VersionInfo
    created: bool  # False: these bytes were already this task's version ``info.version``


@dataclass(frozen=True)
class AliasChange:
    task: str
    alias: str
    version: int
    at: float
    by: str


@dataclass
class RecoveryReport:
    removed_temp: list[Path] = field(default_factory=list)
    removed_orphans: list[Path] = field(default_factory=list)
    bad_versions: list[tuple[str, int, str]] = field(default_factory=list)  # task, version, why

    @property
    def clean(self) -> bool:
        return not self.bad_versions


# --- names and references ------------------------------------------------------------------


def check_task(task: object) -> str:
    if not isinstance(task, str) or not _TASK_RE.match(task):
        raise BadRequestError(
            f"bad task name {task!r}: use 1-64 letters, digits, '_' or '-', starting with a letter or digit"
        )
    return task


def check_alias(alias: object) -> str:
    if not isinstance(alias, str) or not _ALIAS_RE.match(alias) or _VERSION_RE.match(alias):
        raise BadRequestError(
            f"bad alias {alias!r}: use 1-32 lower-case letters, digits, '_' or '-', starting with a letter"
        )
    if alias == LATEST:
        raise BadRequestError(f"alias '{LATEST}' is implicit (the highest version) and cannot be moved")
    return alias


def check_by(by: object) -> str:
    if not isinstance(by, str) or not by.strip() or len(by) > 128 or not by.isprintable():
        raise BadRequestError(f"bad publisher name {by!r}: give 1-128 printable characters")
    return by.strip()


def parse_ref(ref: object) -> int | str:
    """A version reference: an int / '3' / 'v3' -> version number; 'latest' or an alias -> name."""
    if isinstance(ref, bool):
        raise BadRequestError(f"bad model reference {ref!r}")
    if isinstance(ref, int):
        if ref < 1:
            raise BadRequestError(f"bad version {ref}: versions start at 1")
        return ref
    if isinstance(ref, str):
        m = _VERSION_RE.match(ref)
        if m:
            return parse_ref(int(m.group(1)))
        if ref == LATEST or _ALIAS_RE.match(ref):
            return ref
    raise BadRequestError(f"bad model reference {ref!r}: give a version (3 or v3), 'latest' or an alias name")


def check_model_id(model_id: object) -> str:
    """A content id: 16 to 64 lower-case hex digits (a prefix of the sha256)."""
    if not isinstance(model_id, str) or not _HEX_RE.match(model_id):
        raise BadRequestError(f"bad model id {model_id!r}: give 16 to 64 lower-case hex digits of the sha256")
    return model_id


def split_task_ref(text: str, default_ref: str = LATEST) -> tuple[str, int | str]:
    """'valve@active' -> ('valve', 'active'); 'valve' -> ('valve', default_ref)."""
    task, _, ref = text.partition("@")
    return check_task(task), parse_ref(ref if ref else default_ref)


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _to_json(value: Any) -> str:
    def fallback(obj: Any) -> Any:
        if hasattr(obj, "tolist"):  # numpy arrays and scalars
            return obj.tolist()
        if isinstance(obj, (set, frozenset, tuple)):
            return list(obj)
        if isinstance(obj, bytes):
            return obj.hex()
        return str(obj)

    return json.dumps(value, default=fallback, sort_keys=True, allow_nan=False)


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


# --- the store -----------------------------------------------------------------------------


class Store:
    """A model registry on disk. Safe to share between threads of one process, and between
    processes (SQLite serializes writers; blob writes are atomic and idempotent)."""

    def __init__(
        self,
        root: str | os.PathLike[str],
        validator: Validator | None = None,
        *,
        recover: bool = True,
        max_model_bytes: int = MAX_MODEL_BYTES,
    ):
        self.root = Path(root)
        self.validator: Validator = validator or tphsmm_validator
        self.max_model_bytes = int(max_model_bytes)
        self._blobs = self.root / BLOB_DIR
        self._lock = threading.RLock()
        try:
            self._blobs.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise RegistryError(f"cannot create store directory {self.root}: {exc}") from None
        self._lock_fd = os.open(self.root / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            self._db = self._connect()
        except BaseException:
            os.close(self._lock_fd)
            raise
        self.last_recovery: RecoveryReport | None = self.recover() if recover else None

    # -- lifecycle

    def _connect(self) -> sqlite3.Connection:
        path = self.root / DB_NAME
        try:
            db = sqlite3.connect(path, isolation_level=None, check_same_thread=False, timeout=30.0)
            db.row_factory = sqlite3.Row
            mode = db.execute("PRAGMA journal_mode=WAL").fetchone()[0]
            if mode.lower() != "wal":
                raise RegistryError(f"store database {path}: cannot enable WAL mode (got {mode})")
            db.execute("PRAGMA synchronous=FULL")  # a commit survives power loss, not just kill -9
            db.execute("PRAGMA foreign_keys=ON")
            version = db.execute("PRAGMA user_version").fetchone()[0]
            if version not in (0, SCHEMA_VERSION):
                raise RegistryError(f"store database {path}: schema version {version}, expected {SCHEMA_VERSION}")
            db.executescript(_SCHEMA)
            db.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
        except sqlite3.DatabaseError as exc:
            raise RegistryError(f"store database {path} is unreadable: {exc}") from None
        return db

    def close(self) -> None:
        with self._lock:
            if self._db is not None:
                self._db.close()
                self._db = None  # type: ignore[assignment]
                os.close(self._lock_fd)

    def __enter__(self) -> Store:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def _file_lock(self, mode: int) -> Iterator[None]:
        fcntl.flock(self._lock_fd, mode)
        try:
            yield
        finally:
            fcntl.flock(self._lock_fd, fcntl.LOCK_UN)

    @contextmanager
    def _transaction(self) -> Iterator[sqlite3.Connection]:
        # BEGIN IMMEDIATE takes the write lock up front, so "next version" cannot race.
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield self._db
        except BaseException:
            self._db.execute("ROLLBACK")
            raise
        else:
            self._db.execute("COMMIT")

    # -- blobs

    def blob_path(self, sha256: str) -> Path:
        return self._blobs / sha256[:2] / sha256

    def _write_blob(self, sha256: str, data: bytes) -> None:
        """Make ``data`` durable at its content address (idempotent; repairs a damaged blob)."""
        final = self.blob_path(sha256)
        if final.exists():
            try:
                if sha256_hex(final.read_bytes()) == sha256:
                    return
            except OSError:
                pass  # unreadable: replace it below
        directory = final.parent
        if not directory.exists():
            directory.mkdir(exist_ok=True)
            _fsync_dir(self._blobs)
        fd, tmp = tempfile.mkstemp(prefix=TEMP_PREFIX, dir=directory)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, final)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        _fsync_dir(directory)

    def _read_blob(self, info: VersionInfo) -> bytes:
        path = self.blob_path(info.sha256)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            raise CorruptBlobError(
                f"{info.task} v{info.version}: stored model file {path} is missing"
            ) from None
        except OSError as exc:
            raise CorruptBlobError(f"{info.task} v{info.version}: cannot read {path}: {exc}") from None
        actual = sha256_hex(data)
        if actual != info.sha256:
            raise CorruptBlobError(
                f"{info.task} v{info.version}: stored model file is corrupt "
                f"(sha256 {actual[:16]}..., expected {info.sha256[:16]}...)"
            )
        return data

    # -- writes

    def publish(
        self,
        data: bytes,
        *,
        by: str,
        now: float,
        task: str | None = None,
        alias: str | None = None,
        note: str | None = None,
    ) -> PublishResult:
        """Validate ``data`` and store it as the task's next version (or return the version
        already holding these exact bytes). ``alias``, if given, is moved to that version.
        Nothing is written before validation passes."""
        by = check_by(by)
        if task is not None:
            check_task(task)
        if alias is not None:
            check_alias(alias)
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise InvalidModelError(f"model file must be bytes, got {type(data).__name__}")
        data = bytes(data)
        if not data:
            raise InvalidModelError("model file is empty")
        if len(data) > self.max_model_bytes:
            raise InvalidModelError(f"model file is {len(data)} bytes, more than the limit of {self.max_model_bytes}")
        checked = self.validator(data)
        meta = dict(checked.metadata)
        file_task = meta.get("task")
        if task is None:
            if not file_task:
                raise BadRequestError("no task given and the model file names none")
            task = check_task(file_task)
        elif file_task and file_task != task:
            raise InvalidModelError(f"model file is for task {file_task!r}, not {task!r}")
        body = checked.data
        sha = sha256_hex(body)
        hyper = meta.get("hyperparameters") or {}
        dataset_hash = meta.get("dataset_hash")
        try:
            hyper_json, meta_json = _to_json(hyper), _to_json(meta)
        except ValueError as exc:  # NaN/inf in metadata
            raise InvalidModelError(f"model metadata cannot be stored: {exc}") from None

        with self._lock, self._file_lock(fcntl.LOCK_SH):
            existing = self._find_by_sha(task, sha)
            if existing is not None:
                self._write_blob(sha, body)  # no-op unless the blob was damaged
                if alias is not None:
                    self._set_alias(task, alias, existing.version, now=now, by=by)
                return PublishResult(self._get_version(task, existing.version), created=False)
            self._write_blob(sha, body)
            with self._transaction() as db:
                again = self._find_by_sha(task, sha)  # another process may have won the race
                if again is not None:
                    version, created = again.version, False
                else:
                    row = db.execute("SELECT MAX(version) FROM versions WHERE task=?", (task,)).fetchone()
                    version, created = (row[0] or 0) + 1, True
                    db.execute(
                        "INSERT INTO versions (task, version, sha256, size, published_at, published_by,"
                        " dataset_hash, hyperparameters, metadata, note) VALUES (?,?,?,?,?,?,?,?,?,?)",
                        (task, version, sha, len(body), float(now), by,
                         None if dataset_hash is None else str(dataset_hash), hyper_json, meta_json, note),
                    )
                if alias is not None:
                    self._set_alias_in(db, task, alias, version, now=now, by=by)
        return PublishResult(self._get_version(task, version), created=created)

    def promote(self, task: str, version: int | str, alias: str, *, by: str, now: float) -> VersionInfo:
        """Point ``alias`` at ``version`` (a number or another reference) of ``task``."""
        check_task(task)
        check_alias(alias)
        by = check_by(by)
        with self._lock:
            target = self.resolve(task, version)
            self._set_alias(task, alias, target.version, now=now, by=by)
            return self._get_version(task, target.version)

    def _set_alias(self, task: str, alias: str, version: int, *, now: float, by: str) -> None:
        with self._transaction() as db:
            self._set_alias_in(db, task, alias, version, now=now, by=by)

    @staticmethod
    def _set_alias_in(db: sqlite3.Connection, task: str, alias: str, version: int, *, now: float, by: str) -> None:
        db.execute(
            "INSERT INTO aliases (task, alias, version, updated_at, updated_by) VALUES (?,?,?,?,?)"
            " ON CONFLICT (task, alias) DO UPDATE SET version=excluded.version,"
            " updated_at=excluded.updated_at, updated_by=excluded.updated_by",
            (task, alias, version, float(now), by),
        )
        db.execute(
            "INSERT INTO alias_log (task, alias, version, at, by) VALUES (?,?,?,?,?)",
            (task, alias, version, float(now), by),
        )

    # -- reads

    def _row_to_info(self, row: sqlite3.Row) -> VersionInfo:
        aliases = tuple(
            r[0]
            for r in self._db.execute(
                "SELECT alias FROM aliases WHERE task=? AND version=? ORDER BY alias", (row["task"], row["version"])
            )
        )
        return VersionInfo(
            task=row["task"],
            version=row["version"],
            sha256=row["sha256"],
            size=row["size"],
            published_at=row["published_at"],
            published_by=row["published_by"],
            dataset_hash=row["dataset_hash"],
            hyperparameters=json.loads(row["hyperparameters"]),
            metadata=json.loads(row["metadata"]),
            note=row["note"],
            aliases=aliases,
        )

    def _find_by_sha(self, task: str, sha: str) -> VersionInfo | None:
        row = self._db.execute("SELECT * FROM versions WHERE task=? AND sha256=?", (task, sha)).fetchone()
        return None if row is None else self._row_to_info(row)

    def _get_version(self, task: str, version: int) -> VersionInfo:
        row = self._db.execute("SELECT * FROM versions WHERE task=? AND version=?", (task, version)).fetchone()
        if row is None:
            if not self._task_exists(task):
                raise NotFoundError(f"no task {task!r} in the registry")
            raise NotFoundError(f"task {task!r} has no version {version}")
        return self._row_to_info(row)

    def _task_exists(self, task: str) -> bool:
        return self._db.execute("SELECT 1 FROM versions WHERE task=? LIMIT 1", (task,)).fetchone() is not None

    def resolve(self, task: str, ref: int | str = LATEST) -> VersionInfo:
        """The version a reference names: a number, 'latest', or an alias."""
        check_task(task)
        ref = parse_ref(ref)
        with self._lock:
            if isinstance(ref, int):
                return self._get_version(task, ref)
            if ref == LATEST:
                row = self._db.execute("SELECT MAX(version) FROM versions WHERE task=?", (task,)).fetchone()
                if row[0] is None:
                    raise NotFoundError(f"no task {task!r} in the registry")
                return self._get_version(task, row[0])
            row = self._db.execute("SELECT version FROM aliases WHERE task=? AND alias=?", (task, ref)).fetchone()
            if row is None:
                if not self._task_exists(task):
                    raise NotFoundError(f"no task {task!r} in the registry")
                have = self.aliases(task)
                latest = have.get(LATEST)
                listed = ", ".join(f"{a} -> v{v}" for a, v in have.items())
                raise NotFoundError(f"task {task!r} has no alias {ref!r} (it has {listed}); "
                                    f"fix: fathom model promote {task} {latest} {ref}")
            return self._get_version(task, row[0])

    def resolve_id(self, model_id: str) -> VersionInfo:
        """The (earliest) version whose sha256 starts with ``model_id``."""
        model_id = check_model_id(model_id)
        with self._lock:
            rows = self._db.execute(
                "SELECT * FROM versions WHERE substr(sha256, 1, ?) = ? ORDER BY published_at, task, version",
                (len(model_id), model_id),
            ).fetchall()
            if not rows:
                raise NotFoundError(f"no model with id {model_id} in the registry")
            if len({r["sha256"] for r in rows}) > 1:
                raise BadRequestError(f"model id {model_id} is ambiguous: give more hex digits")
            return self._row_to_info(rows[0])

    def read(self, task: str, ref: int | str = LATEST) -> tuple[VersionInfo, bytes]:
        """A version's info and its file bytes, checked against the stored sha256."""
        info = self.resolve(task, ref)
        return info, self._read_blob(info)

    def read_id(self, model_id: str) -> tuple[VersionInfo, bytes]:
        info = self.resolve_id(model_id)
        return info, self._read_blob(info)

    def tasks(self) -> list[str]:
        with self._lock:
            return [r[0] for r in self._db.execute("SELECT DISTINCT task FROM versions ORDER BY task")]

    def versions(self, task: str) -> list[VersionInfo]:
        check_task(task)
        with self._lock:
            rows = self._db.execute("SELECT * FROM versions WHERE task=? ORDER BY version", (task,)).fetchall()
            return [self._row_to_info(r) for r in rows]

    def aliases(self, task: str) -> dict[str, int]:
        """Explicit aliases of ``task`` plus the implicit 'latest' (absent for an unknown task)."""
        check_task(task)
        with self._lock:
            out = {r[0]: r[1] for r in self._db.execute(
                "SELECT alias, version FROM aliases WHERE task=? ORDER BY alias", (task,))}
            row = self._db.execute("SELECT MAX(version) FROM versions WHERE task=?", (task,)).fetchone()
            if row[0] is not None:
                out[LATEST] = row[0]
            return out

    def alias_history(self, task: str) -> list[AliasChange]:
        check_task(task)
        with self._lock:
            return [
                AliasChange(r["task"], r["alias"], r["version"], r["at"], r["by"])
                for r in self._db.execute("SELECT * FROM alias_log WHERE task=? ORDER BY id", (task,))
            ]

    # -- recovery and checking

    def recover(self) -> RecoveryReport:
        """Remove what an interrupted publish may have left (temp files, blobs without a row)
        and check every committed version's blob. Holds the store's lock exclusively, so a
        publish in flight in another process is never mistaken for debris."""
        report = RecoveryReport()
        with self._lock, self._file_lock(fcntl.LOCK_EX):
            committed = {r[0] for r in self._db.execute("SELECT DISTINCT sha256 FROM versions")}
            for sub in sorted(p for p in self._blobs.iterdir() if p.is_dir()):
                for path in sorted(sub.iterdir()):
                    if path.name.startswith(TEMP_PREFIX):
                        path.unlink(missing_ok=True)
                        report.removed_temp.append(path)
                    elif re.fullmatch(r"[0-9a-f]{64}", path.name) and path.name not in committed:
                        path.unlink(missing_ok=True)
                        report.removed_orphans.append(path)
                if report.removed_temp or report.removed_orphans:
                    _fsync_dir(sub)
            report.bad_versions = self._check_blobs()
        return report

    def verify(self) -> list[tuple[str, int, str]]:
        """(task, version, problem) for every committed version whose blob is missing or damaged."""
        with self._lock:
            return self._check_blobs()

    def _check_blobs(self) -> list[tuple[str, int, str]]:
        bad = []
        for row in self._db.execute("SELECT * FROM versions ORDER BY task, version").fetchall():
            info = self._row_to_info(row)
            try:
                self._read_blob(info)
            except CorruptBlobError as exc:
                bad.append((info.task, info.version, str(exc)))
        return bad
