# Ladder step: + epsilon decay 0.97 per episode.
extends: ladder_gamma.yaml
epsilon: {decay: 0.97}
