"""Who may join an island and what each may do there: Zenoh's own protections on the routers.

Authenticated transport: every session logs in to its island's router with a user name and a
password (Zenoh's usrpwd), one user per service, with random passwords written per deployment
(:func:`write_credentials`: ``fathom up`` into the run folder, compose's prepare step into the
key volume) in the router's dictionary format, ``user:password`` per line. A session without
valid credentials cannot open a transport to a router at all, so a rogue router-mode session
cannot join either island, let alone bridge them.

Access control (:func:`acl_config`): on top, each router refuses (ingress) the puts and
queryable declarations of a key from every user but the one service that owns it there (the
engine alone puts arm targets, the arm alone arm states, the link alone what crosses the
link...), and the liveliness tokens the same way (only the link may say it is alive, only the
registry its boot token). Default permission is allow, so subscriptions and queries, which the signed
envelopes already make harmless to the arm, stay as they are.
"""

from __future__ import annotations

import os
import secrets
from pathlib import Path

from fathom.wire import keys

ENV_CREDENTIALS = "FATHOM_ZENOH_CREDENTIALS"  # the dictionary file
ENV_USER = "FATHOM_ZENOH_USER"  # this process's user in it

ISLAND_USERS = {
    "onshore": ("operator", "registry", "link", "watch"),
    "offshore": ("arm", "engine", "link", "watch", "ros2", "robot"),
}
USERS = tuple(sorted({u for users in ISLAND_USERS.values() for u in users}))

_LINK_OWN = (keys.LINK_HEARTBEAT + "/**", keys.LINK_STATS)
# ROS 2 on the offshore island (rmw_zenoh's keys start with the domain id): only the ROS 2 face
# ("ros2") may put what it publishes; /joint_states the face or the arm behind ros2_control
# ("robot": the MuJoCo arm as a ROS 2 node stands in for it); only the arm backend ("arm") the
# controller's commands. These keys never cross the link (it forwards fathom's own keys only).
ROS2_FACE_PUTS = ("*/**/tf/**", "*/**/tf_static/**", "*/**/fathom/**")
ROS2_STATE_PUTS = ("*/**/joint_states/**",)
ROS2_COMMAND_PUTS = ("*/**/joint_trajectory/**", "*/**/commands/**")
# (keys, owner or owners): only they may put them on that island
PUT_OWNERS = {
    "offshore": [
        (ROS2_FACE_PUTS, "ros2"),
        (ROS2_STATE_PUTS, ("ros2", "robot")),
        (ROS2_COMMAND_PUTS, "arm"),
        ((keys.ARM_TARGET,), "engine"),
        ((keys.ARM_STATE, keys.ARM_FRAMES, keys.ARM_STATE_DOWN, keys.ARM_CAMERA, keys.ARM_LOOP), "arm"),
        ((keys.ENGINE_STATUS, keys.ENGINE_PREDICTION), "engine"),
        (tuple(keys.UPLINK_PUTS) + _LINK_OWN, "link"),
    ],
    "onshore": [
        (tuple(keys.UPLINK_PUTS), "operator"),
        (tuple(keys.DOWNLINK_PUTS) + _LINK_OWN, "link"),
    ],
}
# (keys, owner): only the owner may declare a queryable on them on that island
QUERYABLE_OWNERS = {
    "offshore": [((keys.REGISTRY_ALL, keys.LINK_CONTROL), "link")],
    "onshore": [((keys.REGISTRY_ALL,), "registry"), ((keys.LINK_CONTROL,), "link")],
}

# (keys, owner): only the owner may declare a liveliness token on them on that island
TOKEN_OWNERS = {
    "offshore": [((keys.LINK_ALIVE,), "link")],
    "onshore": [((keys.LINK_ALIVE,), "link"), ((f"{keys.REGISTRY_ALIVE}/**",), "registry")],
}


class CredentialsError(ValueError):
    """Unreadable credentials, or no entry for the user this process runs as."""


def write_credentials(path: str | Path) -> Path:
    """A new dictionary of random passwords for every service user, readable by its owner only;
    an existing file is kept (compose restarts reuse the deployment's credentials)."""
    path = Path(path)
    if path.exists():
        read_credentials(path)  # still a valid one: fail here, clearly, not at a router
        return path
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        for user in USERS:
            f.write(f"{user}:{secrets.token_hex(24)}\n")
    return path


def read_credentials(path: str | Path) -> dict[str, str]:
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except OSError as exc:
        raise CredentialsError(f"cannot read Zenoh credentials {path}: {exc.strerror or exc}") from None
    out = {}
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        user, sep, password = line.partition(":")
        if not sep or not user or len(password) < 16:
            raise CredentialsError(f"{path}, line {n}: expected 'user:password' with a password of >= 16 characters")
        out[user] = password
    return out


def client_login(credentials: str | Path, user: str) -> tuple[str, str]:
    users = read_credentials(credentials)
    if user not in users:
        raise CredentialsError(f"no Zenoh user {user!r} in {credentials} (users: {', '.join(sorted(users))})")
    return user, users[user]


def acl_config(island: str) -> dict:
    """Zenoh ``access_control`` for one island's router (see the module's docstring)."""
    if island not in ISLAND_USERS:
        raise ValueError(f"unknown island {island!r}; expected one of {', '.join(ISLAND_USERS)}")
    users = ISLAND_USERS[island]
    rules, subjects, policies = [], [], []
    owned = [("put", ["put", "delete"], PUT_OWNERS[island]), ("queryable", ["declare_queryable"], QUERYABLE_OWNERS[island]),
             ("token", ["liveliness_token"], TOKEN_OWNERS[island])]
    for kind, messages, table in owned:
        for n, (key_exprs, owner) in enumerate(table):
            owners = (owner,) if isinstance(owner, str) else tuple(owner)
            rid, sid = f"{kind}-{n}-{'-'.join(owners)}-only", f"not-{'-'.join(owners)}"
            rules.append({"id": rid, "messages": messages, "flows": ["ingress"], "permission": "deny",
                          "key_exprs": list(key_exprs)})
            if not any(s["id"] == sid for s in subjects):
                subjects.append({"id": sid, "usernames": [u for u in users if u not in owners] or ["-"]})
            policies.append({"id": f"policy-{rid}", "rules": [rid], "subjects": [sid]})
    return {"enabled": True, "default_permission": "allow", "rules": rules, "subjects": subjects, "policies": policies}
