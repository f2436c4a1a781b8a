"""Statistics of Section 6.2: Student / Welch t-tests and mean +- 95 % confidence interval."""

from dataclasses import dataclass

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
