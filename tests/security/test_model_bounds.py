"""Hostile model files are refused with ModelFileError at the registry's door and the engine's
load: bounds on every field, and no other exception type for any mutation."""

import copy
import time

import msgpack
import numpy as np
import pytest

from fathom.scenario import ROOT
from fathom.registry.errors import InvalidModelError
from fathom.services.registry.validate import tphsmm_validator
from fathom.tphsmm import TPHSMM, ModelFileError

GOOD = (ROOT / "models" / "valve.tphsmm").read_bytes()


def _doc():
    return msgpack.unpackb(GOOD, raw=False)


def _pack(doc) -> bytes:
    return msgpack.packb(doc, use_bin_type=True)


def _array(a):
    a = np.ascontiguousarray(a, dtype="<f8")
    return {"dtype": "<f8", "shape": list(a.shape), "data": a.tobytes()}


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d["metadata"].update(d_max=10**7), "d_max"),
    (lambda d: d["metadata"]["hyperparameters"].update(d_max=10**7), "d_max"),
    (lambda d: d["arrays"].update(duration_mean=_array(np.frombuffer(d["arrays"]["duration_mean"]["data"]) * 1e4)), "duration_mean"),
    (lambda d: d["arrays"].update(duration_m2=_array(np.frombuffer(d["arrays"]["duration_m2"]["data"]) * 1e8)), "duration spread"),
    (lambda d: d["metadata"].update(n_states=10**6), "n_states"),
    (lambda d: d["metadata"].update(n_iter=[1, 2]), "n_iter"),
    (lambda d: d["metadata"].update(blocks=[3, 99]), "blocks"),
    (lambda d: d["metadata"]["hyperparameters"].update(dt=float("nan")), "dt"),
    (lambda d: d["metadata"]["hyperparameters"].update(control_cost=-1.0), "control_cost"),
    (lambda d: d["arrays"]["means"].update(shape=[2**31, 2**31, 2**31]), "means"),
    (lambda d: d["arrays"]["priors"].update(shape=[True]), "priors"),
])
def test_out_of_bounds_fields_are_refused(mutate, message):
    doc = _doc()
    mutate(doc)
    t = time.perf_counter()
    with pytest.raises(ModelFileError, match=message):
        TPHSMM.from_bytes(_pack(doc))
    assert time.perf_counter() - t < 0.5  # refused before any work sized by the field
    with pytest.raises(InvalidModelError):
        tphsmm_validator(_pack(doc))


JUNK = [None, True, -1, 0, 2**63, 1e308, float("inf"), "x" * 300, b"\x00" * 9, [], [1, "a"], {"a": 1}, {}]


def test_every_field_mutated_gives_only_model_file_errors():
    """Each metadata field, hyperparameter and array spec entry replaced by each junk value:
    the file is refused with ModelFileError (or still loads) and nothing else escapes."""
    rng = np.random.default_rng(0)
    base = _doc()
    paths = [("metadata", k) for k in base["metadata"]]
    paths += [("metadata", "hyperparameters", k) for k in base["metadata"]["hyperparameters"]]
    paths += [("arrays", a, f) for a in base["arrays"] for f in ("dtype", "shape", "data")]
    tried = refused = 0
    for path in paths:
        for junk in JUNK:
            doc = copy.deepcopy(base)
            node = doc
            for p in path[:-1]:
                node = node[p]
            node[path[-1]] = junk
            tried += 1
            try:
                TPHSMM.from_bytes(_pack(doc))
            except ModelFileError:
                refused += 1
    assert tried > 500 and refused > 0.9 * tried
    # and random byte flips of the whole file
    for _ in range(300):
        b = bytearray(GOOD)
        for i in rng.integers(0, len(b), size=3):
            b[i] = int(rng.integers(256))
        try:
            TPHSMM.from_bytes(bytes(b))
        except ModelFileError:
            pass


def test_the_example_model_still_loads():
    assert TPHSMM.from_bytes(GOOD).model_id == TPHSMM.load(ROOT / "models" / "valve.tphsmm").model_id


def test_a_fitted_models_list_hyperparameter_passes_and_a_long_one_is_refused(tmp_path):
    """states_range (n_states="auto") is a list: bounded per entry and in length."""
    from fathom.tphsmm.model_file import ModelFileError, _check_hyperparameters

    _check_hyperparameters({"states_range": [2, 8], "n_states": "auto"})
    with pytest.raises(ModelFileError, match="states_range"):
        _check_hyperparameters({"states_range": [2, 10 ** 9]})
    with pytest.raises(ModelFileError, match="at most"):
        _check_hyperparameters({"states_range": list(range(100))})
    with pytest.raises(ModelFileError, match="wrong type"):
        _check_hyperparameters({"states_range": ["a", 3]})
