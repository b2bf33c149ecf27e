"""fathom sim: the cores in one process on a virtual clock."""

import numpy as np
import pytest

from fathom.orchestration.runner.sim import run_sim
from fathom.scenario import load_scenario

pytestmark = pytest.mark.timeout(300)


def test_sim_is_deterministic_for_a_seed():
    sc = load_scenario("cut-midway")
    a = run_sim(sc, seed=3)
    b = run_sim(sc, seed=3)
    assert a.success and b.success
    assert a.time_to_complete_s == b.time_to_complete_s
    assert a.grasp_pos_error_m == b.grasp_pos_error_m
    assert a.modes == b.modes
    assert a.bandwidth == b.bandwidth
    c = run_sim(sc, seed=4)
    # the seed matters (the operator's performance, perception noise): the runs differ
    assert (c.grasp_pos_error_m, c.modes) != (a.grasp_pos_error_m, a.modes)


@pytest.mark.parametrize("name", ["mixed-geo", "cut-midway", "flapping-leo"])
def test_scenarios_succeed_in_sim(name):
    r = run_sim(load_scenario(name))
    assert r.success, r.reason
    assert r.grasp_pos_error_m < 0.01 and r.grasp_rot_error_deg < 5.0
    assert r.valve_angle_deg >= 89.0
    if name == "cut-midway":
        assert r.autonomous and [m for _, m, _ in r.modes][-2:] == ["autonomous", "hold"]
    # the operator's uplink, coded: a packet at least every 0.5 s while the link is
    # up, a fraction of the 50 Hz samples (over GEO the engine plays the stream 0.25 s behind and
    # interpolates: a few packets a second; over LEO it extrapolates: more)
    coding = r.link_coding
    geo = load_scenario(name).link.tolerances.lag_s > 0
    assert coding["codec"] == "predictive" and r.bandwidth["uplink"]["keys"]["fathom/operator/state"]["messages"] >= 5
    assert coding["packets"] < (0.1 if geo else 0.3) * coding["samples"]
    assert r.bandwidth["uplink"]["kbit_s_mean"] < 100.0
    assert r.sim_s / r.wall_s > 1.0  # faster than real time even on a loaded 2-core machine


def test_direction_changes_of_known_paths():
    from fathom.orchestration.runner.sim import direction_changes

    line = [np.array([0.001 * i, 0.0, 0.0]) for i in range(200)]
    assert direction_changes(line) == pytest.approx(0.0, abs=1e-9)
    # an L: 10 cm along x then 10 cm along y in 2 cm steps -> 10 chords, one right-angle
    # corner among 9 changes of direction
    ell = [np.array([0.02 * i, 0.0, 0.0]) for i in range(6)] + [np.array([0.1, 0.02 * i, 0.0]) for i in range(1, 6)]
    assert direction_changes(ell) == pytest.approx(np.pi / 2 / 9, rel=1e-9)
    # sub-centimetre wobble around a point does not count as motion
    rng = np.random.default_rng(0)
    assert direction_changes([rng.normal(0.0, 0.001, 3) for _ in range(500)]) == 0.0


def test_sim_reports_tool_and_hand_smoothness():
    r = run_sim(load_scenario("mixed-geo"))
    # both paths move (tens of cm) and change direction smoothly: well below a right angle per cm
    assert 0.0 < r.direction_change_rad < 0.6
    assert 0.0 < r.tool_direction_change_rad < 0.6


def test_predictive_codec_cuts_the_uplink_and_keeps_the_task():
    """mixed-geo with the raw 50 Hz stream and with the predictive codec, same seed: the same
    verdict and time within 5 %, a fraction of the operator's packets, the reconstruction
    within the coder's error bounds; the accounting per key has messages/s and kbit/s."""
    sc = load_scenario("mixed-geo")
    raw = run_sim(sc, seed=21, codec="raw")
    coded = run_sim(sc, seed=21, codec="predictive")
    assert raw.success and coded.success
    assert abs(coded.time_to_complete_s / raw.time_to_complete_s - 1.0) < 0.05
    assert coded.link_coding["codec"] == "predictive" and raw.link_coding["codec"] == "raw"
    assert coded.link_coding["packet_ratio"] < 0.25
    up = {r.link_coding["codec"]: r.bandwidth_by_mode["mixed"]["uplink_kbit_s"] for r in (raw, coded)}
    assert up["predictive"] < 0.3 * up["raw"]
    rec = coded.link_coding["reconstruction"]
    assert rec["samples"] > 100
    assert rec["pos_rms_mm"] < 2.0 and rec["pos_max_mm"] < 10.0 and rec["rot_rms_deg"] < 1.0
    key = coded.bandwidth["uplink"]["keys"]["fathom/operator/state"]
    assert 0 < key["messages_s"] < 0.3 * raw.bandwidth["uplink"]["keys"]["fathom/operator/state"]["messages_s"]
    assert key["kbit_s"] > 0


def test_coded_run_carries_no_heartbeats_while_data_flows_and_a_thin_prediction():
    """The coded link's byte savings, in the simulator's accounting: while the coded stream flows the
    link's heartbeats do not cross (the engine still sees the link up throughout), a coded
    packet costs its payload + the 27 B compact envelope + key + modem overhead, and the
    predicted path is a display path of <= 16 poses."""
    from fathom.wire import keys
    from fathom.wire.auth import COMPACT_ENVELOPE_BYTES

    sc = load_scenario("mixed-geo")
    r = run_sim(sc, seed=21, codec="predictive")
    assert r.success
    up = r.bandwidth["uplink"]["keys"]
    down = r.bandwidth["downlink"]["keys"]
    assert up[keys.LINK_HEARTBEAT_UP]["messages"] <= 3  # the 2 Hz heartbeat over ~7 s would be ~14
    assert down[keys.LINK_HEARTBEAT_DOWN]["messages"] <= 3
    assert not any("link" in str(reason) for _, _, reason in r.modes)  # no outage from the missing heartbeats
    state = up[keys.OPERATOR_STATE]
    per_packet = state["bytes"] / state["messages"]
    # a packet: its 17 B head (+ 8 B model id now and then), one or two 39 B knots (rarely
    # more), the envelope, the key as a 2-byte id (once in full) and the modem's 40 B
    head, knot, key = 17, 39, 2
    assert per_packet >= head + knot + COMPACT_ENVELOPE_BYTES + key + 40
    assert per_packet <= head + 8 + 2 * knot + COMPACT_ENVELOPE_BYTES + key + 40 + len(keys.OPERATOR_STATE) / state["messages"]
    pred = down[keys.ENGINE_PREDICTION]
    assert pred["messages"] > 0 and pred["bytes"] / pred["messages"] < 800  # 16 float32 poses + envelope


def test_coded_downlink_shows_the_arm_within_its_tolerance_for_little_more_traffic():
    """The coded downlink: mixed-geo's display stream (the arm's tool pose coded against the
    shared predictor, the display 0.25 s behind) against the raw 1 Hz full state, same seed:
    the display within the 3 mm tolerance of the arm at the time it shows, at a steady age, for
    a few hundred bit/s more; the held 1 Hz copy is centimetres off the arm at the same age."""
    sc = load_scenario("mixed-geo")
    assert sc.link.downlink.codec == "predictive"
    raw_link = sc.link.model_copy(update={"downlink": sc.link.downlink.model_copy(update={"codec": "raw", "full_state_hz": 1.0})})
    raw = run_sim(sc.model_copy(update={"link": raw_link}), seed=21)
    coded = run_sim(sc, seed=21)
    assert raw.success and coded.success
    assert coded.time_to_complete_s == pytest.approx(raw.time_to_complete_s, abs=0.05)  # display only
    d, r = coded.link_coding["downlink"], raw.link_coding["downlink"]
    assert d["codec"] == "predictive" and r["codec"] == "raw" and "packets" not in r
    assert 0.02 < d["packet_ratio"] < 0.06  # 1-3 packets a second of the 50 samples
    shown = d["display"]
    assert shown["samples"] > 100
    assert shown["pos_rms_mm"] < 2.0 and shown["pos_max_mm"] < 6.0 and shown["rot_rms_deg"] < 1.0
    assert shown["age_max_s"] - shown["age_mean_s"] < 0.05  # it plays at a steady lag
    assert shown["pos_rms_mm_at_steady_age"] < 3.0
    assert r["display"]["pos_rms_mm_at_steady_age"] > 20.0  # the held 1 Hz pose, aged up to a second more
    key = "fathom/arm/state/down"
    kb = {x.link_coding["downlink"]["codec"]: x.bandwidth["downlink"]["keys"][key]["kbit_s"] for x in (raw, coded)}
    assert kb["predictive"] < kb["raw"] + 1.0
    assert coded.bandwidth_by_mode["mixed"]["downlink_kbit_s"] <= 8.0  # the downlink target
