"""Score-per-episode figures in the style of the paper's Figures 9-11 (PNG, Agg backend)."""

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
    _finish(figure, axes, title, path)


def plot_comparison(runs, path, title='Moving average of the score',
                    window=MOVING_AVERAGE_WINDOW):
    """Moving averages of several runs on one axis, as in Figure 10; runs = {label: returns}."""
    figure, axes = plt.subplots(figsize=(8, 4.5))
    for label, returns in runs.items():
        axes.plot(range(len(returns)), moving_average(returns, window), linewidth=2.0,
                  label=label)
    _finish(figure, axes, title, path)


def _finish(figure, axes, title, path):
    axes.set_xlabel('Episodes')
    axes.set_ylabel('Score')
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    axes.legend(loc='lower right')
    figure.tight_layout()
    tmp = '%s.tmp.png' % path
    figure.savefig(tmp, dpi=100)
    plt.close(figure)
    os.replace(tmp, path)
