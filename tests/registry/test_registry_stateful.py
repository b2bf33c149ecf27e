"""Random sequences of publish / promote / reopen checked against a plain-Python model."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from hypothesis import settings, strategies as st
from hypothesis.stateful import RuleBasedStateMachine, initialize, invariant, rule
from registry_testlib import standin_model, standin_validator

from fathom.registry.errors import NotFoundError
from fathom.services.registry.store import Store, sha256_hex

TASKS = ("valve", "lever")
ALIASES = ("active", "canary")


class StoreMachine(RuleBasedStateMachine):
    @initialize()
    def open(self):
        self.dir = Path(tempfile.mkdtemp(prefix="registry-sm-"))
        self.store = Store(self.dir, standin_validator)
        self.versions: dict[str, list[str]] = {t: [] for t in TASKS}  # task -> sha per version
        self.aliases: dict[tuple[str, str], int] = {}
        self.now = 0.0

    def teardown(self):
        self.store.close()
        shutil.rmtree(self.dir, ignore_errors=True)

    @rule(task=st.sampled_from(TASKS), seed=st.integers(0, 6), alias=st.none() | st.sampled_from(ALIASES))
    def publish(self, task, seed, alias):
        self.now += 1.0
        data = standin_model(task, seed=seed)
        r = self.store.publish(data, by="prop", now=self.now, alias=alias)
        shas = self.versions[task]
        if sha256_hex(data) in shas:
            assert not r.created and r.info.version == shas.index(sha256_hex(data)) + 1
        else:
            shas.append(sha256_hex(data))
            assert r.created and r.info.version == len(shas)
        if alias:
            self.aliases[(task, alias)] = r.info.version

    @rule(task=st.sampled_from(TASKS), version=st.integers(1, 8), alias=st.sampled_from(ALIASES))
    def promote(self, task, version, alias):
        self.now += 1.0
        if version <= len(self.versions[task]):
            assert self.store.promote(task, version, alias, by="prop", now=self.now).version == version
            self.aliases[(task, alias)] = version
        else:
            try:
                self.store.promote(task, version, alias, by="prop", now=self.now)
            except NotFoundError:
                pass
            else:
                raise AssertionError("promoting to a missing version must fail")

    @rule()
    def reopen(self):
        self.store.close()
        self.store = Store(self.dir, standin_validator)
        assert self.store.last_recovery.clean

    @invariant()
    def matches_model(self):
        for task in TASKS:
            shas = self.versions[task]
            listed = self.store.versions(task)
            assert [(v.version, v.sha256) for v in listed] == [(i + 1, s) for i, s in enumerate(shas)]
            expected = {a: v for (t, a), v in self.aliases.items() if t == task}
            if shas:
                expected["latest"] = len(shas)
            assert self.store.aliases(task) == expected


TestStoreMachine = StoreMachine.TestCase
TestStoreMachine.settings = settings(max_examples=25, stateful_step_count=25, deadline=None)
