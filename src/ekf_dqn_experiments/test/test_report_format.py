"""Markdown tables of the reports: a '|' inside a cell stays inside it."""

from ekf_dqn_experiments.report_format import markdown_table


def test_a_pipe_in_a_label_is_escaped_so_the_row_keeps_its_cells():
    text = markdown_table(['Group', 'Runs'], [['EKF-DQN s_{k|k}', 5]])
    header, rule, row = text.split('\n')
    assert row == '| EKF-DQN s_{k\\|k} | 5 |'
    assert header.count(' | ') + 1 == rule.count('---|') == 2
