# GEO link whose outages replay a recorded trace (traces/example-gaps.csv, relative to this file).
name: trace-replay
description: GEO latency and rates, outages from a trace file
overhead_bytes: 40
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink: {latency_ms: 295, bandwidth_kbps: 256}
downlink: {latency_ms: 295, bandwidth_kbps: 1024}
outages:
  trace: traces/example-gaps.csv
