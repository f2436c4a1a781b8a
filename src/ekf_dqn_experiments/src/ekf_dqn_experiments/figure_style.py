"""The one place that picks matplotlib's backend: reports are made on headless machines."""

import os

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402,F401  (must follow the backend choice)


def save(figure, path):
    """Write to a temporary name first, so a reader never sees half a PNG."""
    tmp = path + '.tmp.png'
    figure.savefig(tmp, dpi=110)
    plt.close(figure)
    os.replace(tmp, path)
