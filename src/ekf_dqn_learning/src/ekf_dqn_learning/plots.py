"""The learner's score figure (PNG, Agg backend): a run's score per episode and its moving
average, as in the paper's Figure 9 (plot_scores, the trainer's scores.png). The figures of a
sweep (Figures 10-12) are ekf_dqn_experiments.paper_plots, which finishes and saves its score
figures with finish_score_plot and save_figure.
"""

import os

import matplotlib

matplotlib.use('Agg')  # headless: runs happen on machines without a display
import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)

from .metrics import MOVING_AVERAGE_WINDOW, moving_average  # noqa: E402


def plot_scores(returns, path, title='Score per episode', window=MOVING_AVERAGE_WINDOW):
    """Per-episode return (light) and its trailing moving average (dark), as in Figure 9."""
    episodes = range(len(returns))
    figure, axes = plt.subplots(figsize=(8, 4.5))
    axes.plot(episodes, returns, color='#9ecae1', linewidth=1.0, label='score')
    axes.plot(episodes, moving_average(returns, window), color='#08519c', linewidth=2.0,
              label='moving average (N=%d)' % window)
    finish_score_plot(figure, axes, title, path)


def finish_score_plot(figure, axes, title, path):
    """Axis labels (episodes, score), title, grid and legend of a score figure; saved."""
    axes.set_xlabel('Episodes')
    axes.set_ylabel('Score')
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    axes.legend(loc='lower right')
    figure.tight_layout()
    save_figure(figure, path)


def save_figure(figure, path):
    """The figure as a 100 dpi PNG, written under a temporary name first and closed."""
    tmp = '%s.tmp.png' % path
    try:
        figure.savefig(tmp, dpi=100)
    finally:
        plt.close(figure)
    os.replace(tmp, path)
