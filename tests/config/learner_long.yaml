# learner_smoke.yaml with 50 episodes: a run that is still going when learner_failure.test
# kills the simulator or the EKF under it.
extends: learner_smoke.yaml
run:
  name: long
  episodes: 50
