# Ladder step: + bearing and distance of the next target (= the default, fixed start).
extends: ladder_heading_target.yaml
features: {target_relative: true}
