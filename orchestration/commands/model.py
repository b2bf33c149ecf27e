"""``fathom model publish|list|show|get|promote|verify``: manage the model registry.

Works directly on a store directory (``--store``, else the ``registry`` settings), or, for
publish/list/show with ``--remote``, through a running ``fathom registry`` over Zenoh.
Bad input (an invalid model file, an unknown version...) exits with status 2 and one clear
line; a rejected file changes nothing in the store.
"""

from __future__ import annotations

import argparse
import json

NAME = "model"
HELP = "publish, list, show and promote versioned TP-HSMM models"


def _common(p: argparse.ArgumentParser, remote: bool = False) -> None:
    p.add_argument("--config", help="YAML settings file (section 'registry')")
    p.add_argument("--store", dest="store_dir", help="store directory (default: registry.store_dir setting)")
    if remote:
        p.add_argument("--remote", action="store_true", help="talk to a running `fathom registry` over Zenoh")
        p.add_argument("--router", help="Zenoh router endpoint for --remote")
        p.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the registry (--remote)")
        p.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file for --remote")
        p.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                       help="--remote without a pre-shared key (development only)")
    p.add_argument("--json", action="store_true", help="machine-readable output")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", metavar="<action>", required=True)

    p = sub.add_parser("publish", help="validate a model file and store it as the task's next version")
    p.add_argument("file", help="model file")
    p.add_argument("--task", help="task name (default: the one the model file names)")
    p.add_argument("--alias", help="also point this alias (e.g. active) at the version")
    p.add_argument("--by", help="who publishes (default: $FATHOM_USER or the login name)")
    p.add_argument("--note", help="free-text note kept with the version")
    _common(p, remote=True)

    p = sub.add_parser("list", help="tasks, versions and aliases")
    p.add_argument("task", nargs="?", help="only this task")
    _common(p, remote=True)

    p = sub.add_parser("show", help="one version and its lineage: TASK[@REF], REF = version, alias or latest")
    p.add_argument("ref", metavar="TASK[@REF]")
    _common(p, remote=True)

    p = sub.add_parser("get", help="write a stored model file (sha256 checked): TASK[@REF] or a model id")
    p.add_argument("ref", metavar="TASK[@REF]|MODEL_ID")
    p.add_argument("-o", "--output", required=True, help="file to write")
    _common(p, remote=True)

    p = sub.add_parser("promote", help="point an alias at a version")
    p.add_argument("task")
    p.add_argument("version", help="version number (or another reference)")
    p.add_argument("alias", help="alias to move, e.g. active")
    p.add_argument("--by", help="who promotes (default: $FATHOM_USER or the login name)")
    _common(p)

    p = sub.add_parser("verify", help="check every stored version against its sha256")
    _common(p)


# --------------------------------------------------------------------------- helpers


def _settings(args):
    from fathom.config import load_settings
    from fathom.services.registry.settings import RegistrySettings

    return load_settings(RegistrySettings, args.config, store_dir=args.store_dir,
                         router=getattr(args, "router", None), insecure_dev=getattr(args, "insecure_dev", None),
                         auth_key_file=getattr(args, "auth_key_file", None))


def _open_store(args, *, create: bool):
    from fathom.services.registry.store import DB_NAME, Store

    settings = _settings(args)
    root = settings.store_dir
    if not create and not (root / DB_NAME).exists():
        raise FileNotFoundError(f"no registry store at {root} (publish a model first, or give --store)")
    return Store(root, max_model_bytes=settings.max_model_bytes)


def _who(given: str | None) -> str:
    import getpass

    from fathom.environment import environment

    if given:
        return given
    return environment().user or getpass.getuser()


def _print_json(obj) -> None:
    print(json.dumps(obj, indent=2, sort_keys=True))


def _client(args):
    """An open session and a RegistryClient with the pre-shared key (use in a ``with``)."""
    from contextlib import contextmanager

    from fathom.bus import open_session
    from fathom.registry.client import RegistryClient
    from fathom.wire.auth import require_key

    settings = _settings(args)
    key = require_key(settings)

    @contextmanager
    def session_and_client():
        with open_session(connect=[settings.router]) as session:
            yield RegistryClient(session, key=key, timeout=args.timeout)

    return session_and_client()


def _entry_dict(info) -> dict:
    from fathom.services.registry.handlers import version_entry

    return version_entry(info).model_dump()


def _describe(d: dict) -> str:
    from datetime import datetime, timezone

    aliases = f" [{', '.join(d['aliases'])}]" if d.get("aliases") else ""
    when = datetime.fromtimestamp(d["published_at"], timezone.utc).strftime("%Y-%m-%d %H:%M:%SZ")
    return (f"{d['task']} v{d['version']}{aliases}  id {d['model_id']}  {d['size']} B  "
            f"by {d['published_by']}  at {when}")


# --------------------------------------------------------------------------- actions


def _publish(args) -> int:
    import time
    from pathlib import Path

    path = Path(args.file)
    if not path.is_file():
        raise FileNotFoundError(f"model file {path} does not exist")
    data = path.read_bytes()
    by = _who(args.by)
    if args.remote:
        with _client(args) as client:
            reply = client.publish(data, by=by, task=args.task, alias=args.alias, note=args.note)
        out, created = reply.ref.model_dump(), reply.created
    else:
        with _open_store(args, create=True) as store:
            result = store.publish(data, task=args.task, alias=args.alias, by=by, note=args.note, now=time.time())
        out, created = _entry_dict(result.info), result.created
    if args.json:
        _print_json({**out, "created": created})
    else:
        state = "published" if created else "already stored as"
        print(f"{state} {out['task']} v{out['version']}  id {out['model_id']}  sha256 {out['sha256']}")
    return 0


def _list(args) -> int:
    if args.remote:
        with _client(args) as client:
            reply = client.list(args.task)
        tasks = [t.model_dump() for t in reply.tasks]
    else:
        from fathom.services.registry.store import LATEST

        with _open_store(args, create=False) as store:
            names = [args.task] if args.task else store.tasks()
            if args.task:
                store.resolve(args.task, LATEST)  # clear not-found error for an unknown task
            tasks = [{"task": t, "aliases": store.aliases(t), "versions": [_entry_dict(v) for v in store.versions(t)]}
                     for t in names]
    if args.json:
        _print_json(tasks)
        return 0
    if not tasks:
        print("no models in the registry")
    for t in tasks:
        aliases = ", ".join(f"{a} -> v{v}" for a, v in sorted(t["aliases"].items()))
        print(f"{t['task']}  ({aliases})")
        for v in t["versions"]:
            print(f"  {_describe(v)}")
    return 0


def _show(args) -> int:
    from fathom.services.registry.store import split_task_ref

    task, ref = split_task_ref(args.ref)
    if args.remote:
        with _client(args) as client:
            version = client.resolve(task, ref).version
            entry = next(v for v in client.list(task).tasks[0].versions if v.version == version)
        out = entry.model_dump()
    else:
        with _open_store(args, create=False) as store:
            info = store.resolve(task, ref)
            out = {**_entry_dict(info), "metadata": dict(info.metadata)}
    if args.json:
        _print_json(out)
        return 0
    print(_describe(out))
    print(f"  sha256          {out['sha256']}")
    print(f"  dataset hash    {out.get('dataset_hash')}")
    print(f"  hyperparameters {json.dumps(out.get('hyperparameters'), sort_keys=True)}")
    if out.get("note"):
        print(f"  note            {out['note']}")
    return 0


def _get(args) -> int:
    import re
    from pathlib import Path

    from fathom.services.registry.store import split_task_ref

    by_id = re.fullmatch(r"[0-9a-f]{16,64}", args.ref) is not None
    target = None if by_id else split_task_ref(args.ref, default_ref="active")
    if args.remote:
        with _client(args) as client:
            if by_id:
                ref, data = client.fetch(model_id=args.ref)
            else:
                ref, data = client.fetch(target[0], target[1])
        out = ref.model_dump()
    else:
        with _open_store(args, create=False) as store:
            info, data = store.read_id(args.ref) if by_id else store.read(*target)
        out = _entry_dict(info)
    path = Path(args.output)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    if args.json:
        _print_json({**out, "path": str(path)})
    else:
        print(f"wrote {out['task']} v{out['version']}  id {out['model_id']}  to {path}")
    return 0


def _promote(args) -> int:
    import time

    with _open_store(args, create=False) as store:
        info = store.promote(args.task, args.version, args.alias, by=_who(args.by), now=time.time())
        out = _entry_dict(info)
    if args.json:
        _print_json(out)
    else:
        print(f"{args.alias} -> {out['task']} v{out['version']}  id {out['model_id']}")
    return 0


def _verify(args) -> int:
    with _open_store(args, create=False) as store:
        report = store.last_recovery
        bad = report.bad_versions if report else store.verify()
        count = sum(len(store.versions(t)) for t in store.tasks())
    if args.json:
        _print_json({"versions": count, "bad": [list(b) for b in bad]})
    else:
        for task, version, why in bad:
            print(f"DAMAGED {task} v{version}: {why}")
        print(f"{count - len(bad)} of {count} versions intact")
    return 1 if bad else 0


def run(args) -> int:
    import sys

    action = {"publish": _publish, "list": _list, "show": _show, "promote": _promote, "verify": _verify,
              "get": _get}[args.action]
    try:
        return action(args)
    except (ConnectionError, TimeoutError) as exc:  # registry unreachable: not bad input, status 1
        print(f"fathom model {args.action}: error: {exc}", file=sys.stderr)
        return 1
