"""Per-step cost of the learner: `python3 -m ekf_dqn_learning.bench [--steps N] [--config F]`.

Times what the learner adds to every control tick while training: the feature vector,
the epsilon-greedy forward pass and observe() (replay write plus the configured updates),
on random states with the replay pre-filled past learning_starts. No environment involved.
"""

import argparse
import time

import numpy as np

from .agents import Transition, make_agent
from .config import load_config, resolve
from .features import FeatureExtractor
from .observation import MissionState, Observation, PredictedState


def measure(config, steps=2000, warmup=200, seed=0, chunk=200):
    """Milliseconds per training step (act + observe): (median, min) over chunks of steps.

    The median of chunks rather than the mean, because the machine is shared and a
    compiler starting up mid-run should not be charged to the learner.
    """
    features = FeatureExtractor.from_config(config)
    agent = make_agent(config, features, seed)
    rng = np.random.default_rng(seed)
    mission = MissionState()

    def random_observation():
        x, y, v, omega = rng.normal(size=4)
        predictions = [PredictedState(p, *rng.normal(size=5))
                       for p in range(1, features.prediction_horizon + 1)]
        sonar = tuple(rng.uniform(0.0, features.sonar_max_range, features.sonar_count)) \
            if features.sonar else None
        return Observation(stamp=0.0, gps_x=x, gps_y=y, odom_v=v, imu_omega=omega,
                           mission=mission, predictions=predictions, sonar_ranges=sonar)

    state = features.extract(random_observation())
    chunk_ms = []
    elapsed = 0.0
    for i in range(warmup + steps):
        obs = random_observation()
        start = time.perf_counter()
        action, _ = agent.act(state)
        next_state = features.extract(obs)
        agent.observe(Transition(state, action, float(rng.normal()), next_state, False))
        elapsed += time.perf_counter() - start
        state = next_state
        if i >= warmup and (i - warmup + 1) % chunk == 0:
            chunk_ms.append(1e3 * elapsed / chunk)
        if (i - warmup + 1) % chunk == 0 or i + 1 == warmup:
            elapsed = 0.0
    return float(np.median(chunk_ms)), float(np.min(chunk_ms))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--config', help='learner YAML (default: built-in defaults)')
    parser.add_argument('--steps', type=int, default=2000)
    args = parser.parse_args(argv)
    config = load_config(args.config) if args.config else resolve({})
    median, best = measure(config, steps=max(args.steps, 200))
    print('%s: %.3f ms per training step (median; best chunk %.3f ms), act + observe'
          % (config['algorithm'], median, best))


if __name__ == '__main__':
    main()
