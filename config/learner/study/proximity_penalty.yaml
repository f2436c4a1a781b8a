# Study (config/experiments/safety_study_default/proximity_penalty.yaml): EKF-DQN(1) as
# ekf_dqn_p1.yaml, with one change, a cost of 0.05 on every tick that ends with a sonar range
# under 0.35 m (the safety node keeps 0.25 m from people). Question: does a policy that pays
# for passing close keep the room the node would otherwise hold it up for?
extends: ../ekf_dqn_p1.yaml
run:
  name: proximity_penalty
reward:
  proximity_penalty: 0.05
  proximity_range: 0.35
