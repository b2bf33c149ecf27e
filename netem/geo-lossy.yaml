# GEO VSAT with a lossy uplink: 5 % Gilbert-Elliott loss in bursts of 4 messages on the uplink
# (the coded operator stream's loss test); otherwise as geo-vsat.
name: geo-lossy
description: GEO VSAT with 5 % burst loss (Gilbert-Elliott, bursts of 4) on the uplink
overhead_bytes: 40
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink:
  latency_ms: 295
  jitter: {distribution: normal, ms: 8}
  bandwidth_kbps: 256
  loss: {model: gilbert_elliott, loss_rate: 0.05, mean_burst: 4}
downlink:
  latency_ms: 295
  jitter: {distribution: normal, ms: 8}
  bandwidth_kbps: 1024
  loss: {model: bernoulli, p: 0.001}
priorities:
  fathom/operator/command: 0
  fathom/operator/state: 1
  fathom/link/heartbeat: 1
  fathom/operator/frames: 2
  fathom/registry: 3
  fathom/engine/status: 3
  fathom/engine/prediction: 4
  fathom/arm/state/down: 5
  fathom/arm/camera: 7
