# Task "paper": EKF horizons one 0.1 s control tick apart (config/ekf.yaml's).
prediction:
  period: 0.1
