"""Package-level guarantees: the core imports without ROS, the benchmark runs."""

import os
import subprocess
import sys

from ekf_dqn_learning.bench import measure
from ekf_dqn_learning.config import resolve

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src')
MODULES = ['actions', 'agents', 'bench', 'config', 'env', 'errors', 'features', 'geodesy',
           'metrics', 'observation', 'plots', 'policy', 'replay', 'reward', 'run_io',
           'schedules', 'seeding', 'tick_sync', 'trainer']


def test_every_module_imports_without_rospy():
    # A fresh interpreter, so modules other tests imported do not hide a rospy import.
    code = ('import sys\n'
            'sys.modules["rospy"] = None  # any "import rospy" now raises ImportError\n'
            + ''.join('import ekf_dqn_learning.%s\n' % m for m in MODULES)
            + 'assert "rospy" not in [m for m in sys.modules if sys.modules[m] is not None]\n')
    env = dict(os.environ, PYTHONPATH=SRC)
    subprocess.run([sys.executable, '-c', code], check=True, env=env)


def test_bench_measures_a_positive_time_for_every_algorithm():
    ekf_features = {'source': 'ekf_prediction', 'prediction_horizon': 2}
    sonar_features = dict(ekf_features, sonar=True)  # the default config's state has the ring
    for overrides in ({'algorithm': 'dqn'}, {'algorithm': 'qlearning'},
                      {'algorithm': 'ekf_dqn', 'features': ekf_features},
                      {'algorithm': 'ekf_dqn', 'features': sonar_features}):
        overrides['dqn'] = {'hidden_layers': [16]}
        median, best = measure(resolve(overrides), steps=200, warmup=70)
        assert 0.0 < best <= median
