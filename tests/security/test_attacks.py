"""Attacks on real processes on loopback (fathom.orchestration.runner.attack): the CI-sized counts; ``fathom
bench security`` runs the full ones (10^4 messages) and prints the figures."""

import pytest

from fathom.orchestration.runner import attack

pytestmark = [pytest.mark.zenoh, pytest.mark.timeout(300)]


def test_bad_targets_never_move_the_arm_also_replayed_after_its_restart(tmp_path):
    f = attack.forged_targets(tmp_path, n=2000, seed=3)
    assert f["sent"] == 2000 and set(f["sent_by_kind"]) == {"forged", "tampered", "unsigned", "replayed"}
    assert f["accepted"] == 0 and f["refused"] == 2000
    assert f["tool_moved_m"] < 1e-3
    # the stream the arm accepted before its kill -9, replayed into the new process
    assert f["accepted_after_restart"] == 0 and f["refused_after_restart"] == 2000
    assert f["tool_moved_after_restart_m"] < 1e-3


def test_unauthenticated_flood_does_not_displace_the_operator_stream(tmp_path):
    f = attack.flood_link(tmp_path, factor=10.0, duration_s=5.0)
    assert f["flood_x_capacity"] >= 10.0
    assert f["operator_delivered_pct"] >= 99.0
    assert f["link_refused"].get("auth_malformed", 0) == f["flood_sent"]  # refused before the queue, counted


def test_ten_megabyte_messages_do_not_reach_the_loop(tmp_path):
    """Dropped in Zenoh's reassembly (the arm's session bounds a message at 64 kB, shared memory
    off): not one reaches the arm's Python callback, none is decoded or verified, and the arm's
    session stays up: genuine targets after them are taken. (Loop lateness with and without
    them is a timing figure: ``fathom bench security``.)"""
    f = attack.oversized_targets(tmp_path, n=12, duration_s=5.0, genuine_after=50)
    seen = f["attack_targets_seen"]
    assert f["attack_steps"] == 5000 and f["keys"] == 7  # the target key and the first six others
    assert seen["targets_oversize"] == 0  # never handed to Python
    assert seen["targets_rejected"] == seen["targets_unauthenticated"] == 0
    assert seen["targets"] == 50  # the genuine ones after the attack


def test_a_rogue_router_session_cannot_bridge_the_islands(tmp_path):
    f = attack.rogue_router(tmp_path)
    assert f["without_credentials_crossed"] > 0  # the control: an open router lets it bridge
    assert f["with_credentials_crossed"] == 0
