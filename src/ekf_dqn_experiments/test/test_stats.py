"""Student's and Welch's t-tests and the mean with its 95 % t-interval (Section 6.2)."""

import math

import numpy as np
import pytest
from scipy import stats as scipy_stats

from ekf_dqn_experiments.stats import format_mean_ci, mean_ci95, student_t_test, welch_t_test

# Table 2 of the paper: success rates (%) of the five tests.
DQN_SUCCESS = [8.66, 5.33, 11.33, 4.66, 12.00]
EKF_DQN_P1_SUCCESS = [20.00, 32.66, 14.00, 22.66, 24.66]


def test_student_and_welch_t_tests_on_table_2():
    student = student_t_test(DQN_SUCCESS, EKF_DQN_P1_SUCCESS)
    assert student.t == pytest.approx(-4.2371, abs=1e-4)
    assert student.p == pytest.approx(0.002849, abs=1e-5) and student.dof == 8
    welch = welch_t_test(DQN_SUCCESS, EKF_DQN_P1_SUCCESS)
    reference = scipy_stats.ttest_ind(DQN_SUCCESS, EKF_DQN_P1_SUCCESS, equal_var=False)
    assert welch.t == pytest.approx(reference.statistic)
    assert welch.p == pytest.approx(reference.pvalue)
    # Welch-Satterthwaite degrees of freedom, by hand.
    va = np.var(DQN_SUCCESS, ddof=1) / 5
    vb = np.var(EKF_DQN_P1_SUCCESS, ddof=1) / 5
    assert welch.dof == pytest.approx((va + vb) ** 2 / (va ** 2 / 4 + vb ** 2 / 4))
    one_sided = welch_t_test(DQN_SUCCESS, EKF_DQN_P1_SUCCESS, alternative='less')
    assert one_sided.p == pytest.approx(welch.p / 2)
    with pytest.raises(ValueError):
        welch_t_test([1.0], [2.0, 3.0])


def test_mean_ci95():
    mean, half = mean_ci95([4.18, 3.89, 4.35, 3.88, 4.77])
    assert mean == pytest.approx(4.214)
    sem = np.std([4.18, 3.89, 4.35, 3.88, 4.77], ddof=1) / math.sqrt(5)
    assert half == pytest.approx(2.776445 * sem, rel=1e-5)
    assert format_mean_ci([1.0, 1.0, 1.0]) == '1.00 ± 0.00'
    assert math.isnan(mean_ci95([2.0])[1])
