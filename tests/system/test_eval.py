"""fathom eval --quick: the paper's evaluations on simulated operators, in CI."""

import json

import pytest

from fathom.orchestration.runner.evaluate import run_eval

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]


def test_eval_quick_meets_the_targets_it_covers(tmp_path):
    results, out = run_eval(quick=True, out_base=tmp_path, workers=2, progress=lambda m: None)
    for name in ("report.md", "results.json", "reproduction.png", "teleop.png", "bandwidth.png"):
        assert (out / name).exists(), name
    saved = json.loads((out / "results.json").read_text())
    assert saved["simulated_operators"] is True
    assert "simulated" in (out / "report.md").read_text()
    # Sect. 5.6: autonomous completion after a cut at a random moment (target >= 99 %)
    assert saved["cut"]["completion_rate"] >= 0.99
    # Sect. 3.5: discrepancy sweep (target 100 %)
    assert saved["discrepancy"]["success_rate"] == 1.0
    # Sect. 5.3: orientation target met; position no worse than the paper's (0.053 m), see the report
    assert saved["rmse"]["test_rot_rad"] <= 0.1
    assert saved["rmse"]["test_pos_m"] <= 0.053
    # Sect. 4: the planar autonomous reproductions (no stated target: the paper's Fig. 5 is
    # qualitative). The full eval's 50 cases give 92-100 % on 2 frames and 96 % on 3 (the misses:
    # the last state's product 2-2.5 cm off, docs/eval); quick's 10 cases allow one miss
    assert all(v["autonomous_success"] >= 0.9 for v in saved["planar"].values())
    # Sects. 5.4-5.5: mixed >= 5x faster than direct over GEO, to the handle (the paper's measure);
    # the simulated person gives 6.1x on these 4 trials (5.8x on the full eval's 15)
    assert saved["teleop"]["mixed"]["success_rate"] == 1.0
    assert saved["teleop"]["direct"]["success_rate"] == 1.0
    assert saved["teleop"]["speedup"] >= 5.0
    assert saved["checks"]["speedup"] is True
    # every codec on the quick profiles, the task unchanged, the reconstruction bounded
    assert "## 8. Coding the operator stream" in (out / "report.md").read_text()
    codecs = saved["codecs"]["profiles"]
    assert all(codecs[p][c]["success_rate"] == 1.0 for p in codecs for c in ("raw", "deadband", "predictive"))
    assert codecs["geo-vsat"]["predictive"]["packet_ratio"] < 0.25
    assert saved["checks"]["coded_reconstruction_rms_mm"] is True
    assert saved["checks"]["coded_reconstruction_rms_deg"] is True
    assert saved["checks"]["coded_reconstruction_max_mm"] is True
    # the kbit/s targets are judged on the mean of the three held-out seeds, as the full eval does
    assert saved["codecs"]["profile_seeds"]["geo-vsat"] == [100, 101, 102]
    assert saved["checks"]["coded_geo_uplink_kbps"] is True and saved["checks"]["coded_geo_downlink_kbps"] is True
    assert "coded_packet_ratio" not in saved["checks"] and "test_rmse_pos" not in saved["checks"]
    assert saved["checks"]["coded_time_vs_raw_geo-vsat"] is True
    # ... whichever one packet is lost: the waiting receiver within the bound, the guessing one not
    one = saved["codecs"]["one_loss"]
    assert saved["checks"]["coded_reconstruction_max_after_any_one_loss_mm"] is True
    assert one["no wait"]["one_lost_pos_max_mm"] > 20.0 and one["predictive"]["kbit_s"] < 3.0
    # ... and the downlink's display: coded, within its tolerance, far closer than the 1 Hz copy
    shown = saved["codecs"]["display"]["geo-vsat"]
    assert shown["coded (shipped)"]["pos_rms_mm"] < 2.0 and shown["coded (shipped)"]["mixed_downlink_kbit_s"] <= 8.0
    assert shown["coded (shipped)"]["steady_rms_mm"] < 0.2 * shown["full state 1 Hz"]["steady_rms_mm"]
    assert "operator's view of the arm" in (out / "report.md").read_text()
