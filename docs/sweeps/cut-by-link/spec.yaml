# The link cut for good at a given moment of the task, over each link profile: does the engine
# finish the task from the model, whatever the link was like before the cut? The robot's valve
# is also moved (<= 30 cm) and turned (<= 60 deg) at random, so an early cut leaves the engine
# a discrepancy it must handle alone (the eval's cut cases stay within 10 cm / 20 deg).
description: link cut for good at 5-95 % of the task, over the five link profiles, valve moved <= 30 cm / turned <= 60 deg
base: cut-midway
overrides:
  success.require_autonomous: false   # a cut in the last moments may find the task already done
parameters:
  cut_at_fraction: {grid: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95]}
  link_profile: {grid: [lab, geo-vsat, leo, l-band, degraded]}
  valve_offset_m: {uniform: [0.0, 0.3]}
  valve_rotation_deg: {uniform: [0, 60]}
cases: 150   # 3 per grid point, each with its own valve move and operator seed
seed: 0
