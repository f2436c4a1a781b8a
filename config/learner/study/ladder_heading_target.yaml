# Ladder step: + heading (sin, cos) and a one-hot of the next target.
extends: ladder_stabilisers.yaml
features: {heading: true, target_one_hot: true}
