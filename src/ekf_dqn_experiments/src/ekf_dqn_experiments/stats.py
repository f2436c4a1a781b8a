"""Statistics of Section 6.2: t-tests, mean +- 95 % intervals (t and bootstrap), Table 2."""

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy import stats as scipy_stats


@dataclass
class TTestResult:
    t: float
    p: float
    dof: float
    equal_var: bool
    alternative: str


def t_test(a, b, equal_var=False, alternative='two-sided'):
    """Two-sample t-test of mean(a) vs mean(b): Welch by default, Student with equal_var.

    The paper compares the per-test success rates of DQN and EKF-DQN (Table 2) this way.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.size < 2 or b.size < 2:
        raise ValueError('a t-test needs at least two samples per group')
    result = scipy_stats.ttest_ind(a, b, equal_var=equal_var, alternative=alternative)
    if equal_var:
        dof = a.size + b.size - 2.0
    else:
        va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
        dof = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1))
    return TTestResult(float(result.statistic), float(result.pvalue), float(dof),
                       bool(equal_var), alternative)


def student_t_test(a, b, alternative='two-sided'):
    return t_test(a, b, equal_var=True, alternative=alternative)


def welch_t_test(a, b, alternative='two-sided'):
    return t_test(a, b, equal_var=False, alternative=alternative)


def mean_ci95(values):
    """(mean, half-width) of the 95 % Student-t confidence interval of the mean."""
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        raise ValueError('no values')
    mean = float(values.mean())
    if values.size == 1:
        return mean, float('nan')
    sem = values.std(ddof=1) / np.sqrt(values.size)
    return mean, float(scipy_stats.t.ppf(0.975, values.size - 1) * sem)


def format_mean_ci(values, digits=2):
    mean, half = mean_ci95(values)
    return '%.*f ± %.*f' % (digits, mean, digits, half)


# --- Bootstrap ------------------------------------------------------------------------------

class BootstrapCI(NamedTuple):
    estimate: float       # the statistic on the data itself
    low: float
    high: float
    confidence: float


def _resample_stats(values, stat, rng, n_resamples):
    """stat() of n_resamples resamples (with replacement) of `values`."""
    idx = rng.integers(0, values.size, size=(n_resamples, values.size))
    samples = values[idx]
    try:
        out = np.asarray(stat(samples, axis=1), dtype=float)
        if out.shape == (n_resamples,):
            return out
    except TypeError:  # a statistic without an axis argument
        pass
    return np.array([stat(row) for row in samples], dtype=float)


def _check_bootstrap_args(n_resamples, confidence):
    if int(n_resamples) < 1:
        raise ValueError('n_resamples must be >= 1')
    if not 0.0 < confidence < 1.0:
        raise ValueError('confidence must be in (0, 1)')


def _percentiles(boot, confidence):
    alpha = 1.0 - confidence
    low, high = np.percentile(boot, [100.0 * alpha / 2.0, 100.0 * (1.0 - alpha / 2.0)])
    return float(low), float(high)


def bootstrap_ci(values, stat=np.mean, n_resamples=10000, confidence=0.95, seed=0):
    """Percentile bootstrap confidence interval of stat(values); same seed, same interval."""
    _check_bootstrap_args(n_resamples, confidence)
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        raise ValueError('no values')
    rng = np.random.default_rng(seed)
    boot = _resample_stats(values, stat, rng, int(n_resamples))
    low, high = _percentiles(boot, confidence)
    return BootstrapCI(float(stat(values)), low, high, float(confidence))


def bootstrap_diff_ci(a, b, stat=np.mean, n_resamples=10000, confidence=0.95, seed=0):
    """Percentile bootstrap interval of stat(a) - stat(b), a and b resampled independently."""
    _check_bootstrap_args(n_resamples, confidence)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.size == 0 or b.size == 0:
        raise ValueError('no values')
    rng = np.random.default_rng(seed)
    boot = (_resample_stats(a, stat, rng, int(n_resamples))
            - _resample_stats(b, stat, rng, int(n_resamples)))
    low, high = _percentiles(boot, confidence)
    return BootstrapCI(float(stat(a) - stat(b)), low, high, float(confidence))


# --- The paper's Table 2 and its t-test --------------------------------------------------------

# Table 2 of the paper, five tests per algorithm: reward average and success rate (%), plus
# the "final" averages as printed. The printed success finals of the two EKF-DQN variants are
# not the means of their five tests (22.80 and 17.46): PAPER_TABLE2 keeps what is printed.
PAPER_TABLE2 = {
    'dqn': {
        'label': 'DQN',
        'reward': (4.18, 3.89, 4.35, 3.88, 4.77), 'reward_final': 4.21,
        'success': (8.66, 5.33, 11.33, 4.66, 12.00), 'success_final': 8.40,
    },
    'ekf_dqn_p1': {
        'label': 'EKF-DQN s_{k+1}',
        'reward': (5.51, 6.59, 4.32, 5.89, 5.50), 'reward_final': 5.56,
        'success': (20.00, 32.66, 14.00, 22.66, 24.66), 'success_final': 22.66,
    },
    'ekf_dqn_p2': {
        'label': 'EKF-DQN s_{k+2}',
        'reward': (5.66, 5.17, 6.26, 4.39, 4.92), 'reward_final': 5.28,
        'success': (22.66, 9.33, 22.66, 22.66, 10.00), 'success_final': 15.26,
    },
}

# The paper's Figure 11: its Q-learning's moving average of the score levels off at about
# 4.5 (read off the figure; the paper prints no number).
PAPER_QLEARNING_PLATEAU = 4.5

# What the paper reports ("a t-Student test on the success rates").
PAPER_T = -3.345
PAPER_P = 0.0102

PAPER_T_TEST_DESCRIPTION = (
    "Student's two-sample t-test (independent samples, pooled variance, 8 degrees of "
    "freedom), two-sided, on the per-test reward average of Table 2, DQN vs EKF-DQN "
    "s_{k+1} (DQN first, hence t < 0). The paper says it tested the success rates, but on "
    "those the same test gives t = -4.237, p = 0.0028; the reward averages give "
    "t = -3.340, p = 0.0102. The remaining gap to the printed t = -3.345 is within the "
    "rounding of the table to two decimals: DQN test 5 = 4.767 and EKF-DQN s_{k+1} test 2 "
    "= 6.586, which print as 4.77 and 6.59, give t = -3.345, p = 0.0102.")


def paper_t_test():
    """The test that reproduces the paper's t = -3.345, p = 0.0102 from Table 2.

    Student's two-sample t-test (independent, pooled variance, df = 8), two-sided, on the
    reward averages of the five tests, DQN vs EKF-DQN s_{k+1}:
    t = -3.3395, p = 0.01024. Not on the success rates, as the paper's text says (those
    give t = -4.237, p = 0.0028). See PAPER_T_TEST_DESCRIPTION and paper_t_test_candidates.
    """
    return student_t_test(PAPER_TABLE2['dqn']['reward'], PAPER_TABLE2['ekf_dqn_p1']['reward'],
                          alternative='two-sided')


def paper_t_test_candidates():
    """Every test tried on Table 2, closest to the paper's (t, p) first.

    Student / Welch / paired, two-sided / one-sided (less, greater), on reward or success,
    for each pair of algorithms. Distance: |t - PAPER_T| / 0.01 + |p - PAPER_P| / 0.001.
    """
    names = ('dqn', 'ekf_dqn_p1', 'ekf_dqn_p2')
    rows = []
    for i, first in enumerate(names):
        for second in names[i + 1:]:
            for metric in ('reward', 'success'):
                a, b = PAPER_TABLE2[first][metric], PAPER_TABLE2[second][metric]
                for alternative in ('two-sided', 'less', 'greater'):
                    tests = (('student', scipy_stats.ttest_ind(a, b, equal_var=True,
                                                               alternative=alternative)),
                             ('welch', scipy_stats.ttest_ind(a, b, equal_var=False,
                                                             alternative=alternative)),
                             ('paired', scipy_stats.ttest_rel(a, b, alternative=alternative)))
                    for test, result in tests:
                        t, p = float(result.statistic), float(result.pvalue)
                        rows.append({'a': first, 'b': second, 'metric': metric, 'test': test,
                                     'alternative': alternative, 't': t, 'p': p,
                                     'distance': abs(t - PAPER_T) / 0.01
                                     + abs(p - PAPER_P) / 0.001})
    return sorted(rows, key=lambda row: row['distance'])
