"""scores.png as it is drawn: what a reader must be able to see on it."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgb

from legible_il.study.report import plot_scores


def _condition(key: str, mean: float, sem: float, n: int) -> dict:
    return {
        "key": key,
        "label": f"RL: told {key}, watched {key}",
        "score": {"mean": mean, "sem": sem},
        "n_participants": n,
        "automatic_score": {"mean": 0.4, "sem": 0.05},
    }


def test_a_zero_bar_shows_the_n_labels_read_and_no_error_bar_leaves_the_plot():
    """Caused: a condition everyone got wrong drew nothing (as if it had no answers), the n
    labels were black on the dark blue bars, and an error bar above 1 ran off the plot."""
    results = {
        "people": {
            "conditions": [_condition("top", 0.0, 0.0, 3), _condition("side", 0.9, 0.25, 4)]
        },
        "simulated": None,
    }
    fig = plot_scores(results)
    try:
        (ax,) = fig.axes
        assert ax.get_ylim()[1] > 0.9 + 0.25  # the whole error bar is inside
        zero_marks = [
            c
            for c in ax.collections
            if isinstance(c, LineCollection) and np.atleast_1d(c.get_linewidth())[0] >= 3
        ]
        assert len(zero_marks) == 1 and zero_marks[0].get_segments()[0][0][1] == 0.0
        texts = {t.get_text(): t for t in ax.texts}
        assert "0" in texts
        for n, top in (("n=3", 0.0), ("n=4", 1.15)):
            label = texts[n]
            assert label.get_position()[1] > top  # above the bar and its error bar
            box = label.get_bbox_patch()
            assert box is not None and to_rgb(box.get_facecolor()) == (1.0, 1.0, 1.0)
            assert sum(to_rgb(label.get_color())) < 0.5  # dark on white
    finally:
        plt.close(fig)
