# Ladder step: + target network (sync 500), Double DQN, Huber loss.
extends: ladder_epsilon.yaml
dqn: {target_network: true, target_sync_every: 500, double_dqn: true, loss: huber}
