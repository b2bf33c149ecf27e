# Low Earth orbit constellation: ~40 ms round trip, a handover every ~15 s with a latency
# spike and lost messages, short loss bursts otherwise.
name: leo
description: LEO, ~40 ms RTT, handover spikes every 15 s, Gilbert-Elliott loss bursts
overhead_bytes: 40
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink:
  latency_ms: 20
  jitter: {distribution: normal, ms: 3}
  bandwidth_kbps: 20000
  loss: {model: gilbert_elliott, loss_rate: 0.005, mean_burst: 3}
downlink:
  latency_ms: 20
  jitter: {distribution: normal, ms: 3}
  bandwidth_kbps: 10000
  loss: {model: gilbert_elliott, loss_rate: 0.005, mean_burst: 3}
handover:
  period_s: 15
  duration_s: 0.4
  offset_s: 7.5
  extra_latency_ms: 80
  loss: 0.3
priorities:            # drop priority by key prefix: 0 is dropped last
  fathom/operator/command: 0
  fathom/operator/state: 1
  fathom/link/heartbeat: 1
  fathom/operator/frames: 2
  fathom/registry: 3
  fathom/engine/status: 3
  fathom/engine/prediction: 4
  fathom/arm/state/down: 5
  fathom/arm/camera: 7
