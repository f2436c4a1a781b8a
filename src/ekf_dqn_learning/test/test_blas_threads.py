"""The learner's BLAS runs one thread unless OPENBLAS_NUM_THREADS says otherwise."""

import os
import subprocess
import sys

import pytest

SRC = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'src')
PROBE = '''
from threadpoolctl import threadpool_info
from ekf_dqn_learning.agents import DQNAgent
from ekf_dqn_learning.schedules import ExponentialSchedule
DQNAgent(3, 3, ExponentialSchedule(), seed=0)
print(sorted({p['num_threads'] for p in threadpool_info() if p['user_api'] == 'blas'}))
'''


def blas_threads_of_an_agent(**variables):
    unset = ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS')
    env = {k: v for k, v in os.environ.items() if k not in unset}
    env.update(variables, PYTHONPATH=SRC)
    out = subprocess.run([sys.executable, '-c', PROBE], env=env, check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    return out.strip()


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2,
                    reason='one CPU: OpenBLAS starts with one thread anyway')
def test_one_blas_thread_unless_openblas_num_threads_is_set():
    # OMP_NUM_THREADS alone does not decide it: Ray sets it in its workers.
    assert blas_threads_of_an_agent() == '[1]'
    assert blas_threads_of_an_agent(OMP_NUM_THREADS='2') == '[1]'
    assert blas_threads_of_an_agent(OPENBLAS_NUM_THREADS='2') == '[2]'
