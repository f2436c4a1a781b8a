# One change on select_by_validation.yaml: 20 greedy episodes a validation round instead of
# 10 (the same rounds), so that a round tells 85 % from 100 % more often.
extends: select_by_validation.yaml
run:
  name: select_by_validation_20
validation:
  episodes: 20
