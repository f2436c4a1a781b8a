# The safety node's network backends and the model each one reads (relative to this folder).
# A name that is not a node ~locator says which one it runs: near_small is the near locator
# with the truncated classifier. Read by bench/node_latency.py and by the safety scenario
# suite (ekf_dqn_experiments.safety_suite); the box detectors (hog, ssd) take their graphs
# from safety.launch, not from here.
near: {locator: near, model: person_near.yaml}
near_small: {locator: near, model: person_near_small/person_near.yaml}
columns: {locator: columns, model: person_columns.yaml}
