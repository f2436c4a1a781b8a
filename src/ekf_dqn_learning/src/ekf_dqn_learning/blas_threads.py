"""One BLAS thread for the networks, so that a run's numbers do not depend on the machine.

OpenBLAS splits a matrix product over as many threads as the machine has cores unless
OPENBLAS_NUM_THREADS says otherwise, and the split changes the order of its sums: the same
run on a machine with another core count has other losses (from the ninth digit on) and in
time takes other actions. One thread is also the faster choice in the ROS stack: the
networks are small, and OpenBLAS's second thread spins between products on the core the
simulator and the EKF need.

An OPENBLAS_NUM_THREADS set in the environment is kept: `OPENBLAS_NUM_THREADS=2` on a
2-core machine reproduces runs made before this pin.
"""

import os

from threadpoolctl import threadpool_limits

ENV_VARIABLE = 'OPENBLAS_NUM_THREADS'
_pinned = False


def pin_blas_threads():
    """Limits the process's BLAS to one thread unless OPENBLAS_NUM_THREADS is set."""
    global _pinned
    if _pinned or os.environ.get(ENV_VARIABLE):
        return
    threadpool_limits(limits=1, user_api='blas')
    _pinned = True
