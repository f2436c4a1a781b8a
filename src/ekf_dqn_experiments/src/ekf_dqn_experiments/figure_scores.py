"""The run's score curve from episodes.csv, with the episodes the report looks at marked."""

from ekf_dqn_learning.metrics import MOVING_AVERAGE_WINDOW, moving_average
from matplotlib.ticker import MaxNLocator

from .figure_style import plt, save


def plot_score_curve(path, title, rows, marked):
    episodes = [int(r['episode']) for r in rows]
    returns = [float(r['return']) for r in rows]
    figure, ax = plt.subplots(figsize=(8.0, 4.0))
    ax.plot(episodes, returns, color='#9ecae1', linewidth=1.0, marker='.', markersize=4,
            label='score')
    ax.plot(episodes, moving_average(returns, MOVING_AVERAGE_WINDOW), color='#08519c',
            linewidth=2.0, label='moving average (N=%d)' % MOVING_AVERAGE_WINDOW)
    by_episode = dict(zip(episodes, returns))
    shown = [e for e in marked if e in by_episode]
    if shown:
        ax.plot(shown, [by_episode[e] for e in shown], linestyle='none', marker='o',
                markersize=8, markerfacecolor='none', markeredgecolor='#d62728',
                markeredgewidth=1.5, label='episodes drawn below')
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel('episode')
    ax.set_ylabel('score (return)')
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc='lower right', fontsize=8)
    figure.tight_layout()
    save(figure, path)
