# Task "paper": the control tick of config/sim.yaml, unchanged (0.1 s, 600 ticks = 60 s).
# Loaded into simulator_node's namespace after sim.yaml and sensors.yaml.
control_period: 0.1
substeps: 5
max_steps: 600
