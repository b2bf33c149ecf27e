# The link cut for good at a given moment of the task, over each link profile: does the engine
# finish the task from the model, whatever the link was like before the cut?
description: link cut for good at 5-95 % of the task, over the five link profiles
base: cut-midway
overrides:
  success.require_autonomous: false   # a cut in the last moments may find the task already done
parameters:
  cut_at_fraction: {grid: [0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95]}
  link_profile: {grid: [lab, geo-vsat, leo, l-band, degraded]}
cases: 150   # 3 per grid point, each with its own operator seed
seed: 0
