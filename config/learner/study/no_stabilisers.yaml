# Default EKF-DQN(1) without target network, Double DQN and Huber loss (paper: none).
extends: ../ekf_dqn_p1.yaml
dqn: {target_network: false, double_dqn: false, loss: mse}
