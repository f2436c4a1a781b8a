# Task "default": the EKF's p-step horizons are p control ticks of 0.5 s ahead.
prediction:
  period: 0.5
