"""models/valve.tphsmm is what `fathom learn` fits today: the command docs/learning.md gives for
it, run again, writes a model whose arrays and plans match the shipped file's. A change to the
fit's defaults that is not carried into the shipped model fails here."""

from pathlib import Path

import msgpack
import numpy as np

from fathom.dataset import load_dataset
from fathom.orchestration.cli import main
from fathom.tphsmm import TPHSMM

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "models" / "valve.tphsmm"
DEMOS = ROOT / "models" / "valve_demos.npz"


def test_the_shipped_model_is_the_current_fit_of_the_first_six_valve_demos(tmp_path, capsys):
    assert msgpack.unpackb(SHIPPED.read_bytes(), raw=False)["version"] == 6
    out = tmp_path / "valve.tphsmm"
    assert main(["learn", str(DEMOS), "--train", "6", "--out", str(out)]) == 0
    assert "collapsed" not in capsys.readouterr().err
    shipped, fresh = TPHSMM.load(SHIPPED), TPHSMM.load(out)
    assert shipped.get_params() == fresh.get_params()
    assert shipped.n_states_ == 5 and shipped.timing_ == "durations" and shipped.path_coefficients_ is not None
    for name in ("means_", "covariances_", "path_coefficients_", "duration_mean_"):
        np.testing.assert_allclose(getattr(fresh, name), getattr(shipped, name), rtol=1e-6, atol=1e-9, err_msg=name)
    # the plans for the two held-out demos, from their starts in their own frames, and a
    # continuation from the middle of one
    demos, frames, _, _ = load_dataset(DEMOS)
    for i in (6, 7):
        a, b = shipped.reproduce(frames[i], demos[i][0]), fresh.reproduce(frames[i], demos[i][0])
        np.testing.assert_allclose(b.x, a.x, atol=1e-6)
        np.testing.assert_array_equal(b.states, a.states)
    pa = shipped.planner(frames[7]).plan(demos[7][80], observed=demos[7][:80])
    pb = fresh.planner(frames[7]).plan(demos[7][80], observed=demos[7][:80])
    np.testing.assert_allclose(pb.x, pa.x, atol=1e-6)
