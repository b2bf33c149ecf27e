# Geostationary VSAT: ~600 ms round trip, asymmetric rates, light loss.
# uplink = onshore -> offshore, downlink = offshore -> onshore (as everywhere in fathom).
name: geo-vsat
description: GEO VSAT, ~600 ms RTT, 256 kbit/s up / 1 Mbit/s down, 0.1 % loss
overhead_bytes: 40         # IP + transport headers per message
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink:
  latency_ms: 295
  jitter: {distribution: normal, ms: 8}
  bandwidth_kbps: 256
  loss: {model: bernoulli, p: 0.001}
downlink:
  latency_ms: 295
  jitter: {distribution: normal, ms: 8}
  bandwidth_kbps: 1024
  loss: {model: bernoulli, p: 0.001}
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
