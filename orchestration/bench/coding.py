"""What coding costs per sample, on the example model's scripted operator stream (pure, no
transport): ``fathom bench link`` includes these figures.

- ``encode_us_per_sample``: the operator's encoder on each 50 Hz sample (the receiver's
  predictor beside the truth, its h_t from the shared model, and the packet when one goes).
- ``decode_us_per_sample``: the engine's side per reconstructed sample (each packet decoded
  as it arrives, and the prediction with its h_t at every engine tick, here one per sample).
- ``..._us_max``: the worst sample of the run (the first calls compile nothing: the mapper's
  kernel is compiled when the model's mapper is built).
"""

from __future__ import annotations

import time

import numpy as np

from fathom.linkcode.stream import StreamDecoder, StreamEncoder


def bench_coding(rounds: int = 3) -> dict:
    from fathom.scenario import load_scenario
    from fathom.services.operator.core import OperatorCore
    from fathom.tphsmm import TPHSMM

    sc = load_scenario("mixed-geo")
    model = TPHSMM.load(sc.path(sc.model))
    op = OperatorCore(sc.operator, model, sc.scene.operator_valve, robot_valve=sc.scene.robot_valve)
    ts, poses, hs = op.scripted_stream()
    weights = op.mapper.importance
    config = sc.link.codec_config("predictive")
    enc_us, dec_us, packets = [], [], 0
    for _ in range(rounds):
        enc, dec = StreamEncoder(config, bytes(8), weights=weights), StreamDecoder(weights=weights)
        rows = [(float(t), x.tolist(), h.tolist()) for t, x, h in zip(ts, poses, hs)]
        for k, (t, x, h) in enumerate(rows):
            t0 = time.perf_counter()
            data = enc.offer(t, k + 1, x, h)
            t1 = time.perf_counter()
            if data is not None:
                dec.receive(t + 0.3, data)
            dec.estimate(t + 0.3)
            t2 = time.perf_counter()
            enc_us.append(1e6 * (t1 - t0))
            dec_us.append(1e6 * (t2 - t1))
        packets += enc.stats.packets
    enc_us, dec_us = np.array(enc_us), np.array(dec_us)
    return {
        "encode_us_per_sample": float(np.median(enc_us)),
        "encode_us_mean": float(enc_us.mean()),
        "encode_us_max": float(enc_us.max()),
        "decode_us_per_sample": float(np.median(dec_us)),
        "decode_us_mean": float(dec_us.mean()),
        "decode_us_max": float(dec_us.max()),
        "coded_packet_ratio": packets / (rounds * len(ts)),
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_coding(), indent=1))
