"""How training episodes end, per group, from synthetic run folders."""

import os

from ekf_dqn_experiments.episode_endings import count_endings, endings_markdown
from test_run_results import COLUMNS, one_group_spec, write_csv, write_run


def row(success=0, collision=0, hit_person=0, timeout=0):
    return {'success': str(success), 'collision': str(collision),
            'hit_person': str(hit_person), 'timeout': str(timeout)}


def test_each_episode_counts_once_and_the_window_starts_where_asked():
    rows = ([row(collision=1)] * 3 + [row(success=1)] * 4 + [row(hit_person=1)] * 2
            + [row(timeout=1)] + [row()])
    assert count_endings(rows) == {'success': 4, 'person': 2, 'wall': 3, 'timeout': 1,
                                   'other': 1}
    assert count_endings(rows, first=3) == {'success': 4, 'person': 2, 'wall': 0,
                                            'timeout': 1, 'other': 1}


def write_endings(run_dir, endings):
    """Replace a run's episodes.csv by one whose episode i ends as endings[i] says."""
    flags = {'s': (1, 0, 0, 0), 'p': (0, 0, 1, 0), 'w': (0, 1, 0, 0), 't': (0, 0, 0, 1)}
    rows = [[i, 50, 1.0] + [flags[e][0], 3, flags[e][1], flags[e][2], flags[e][3]]
            + [0.5, 0.1, 0.2, 25.0, 0.5, 100.0] for i, e in enumerate(endings)]
    write_csv(os.path.join(run_dir, 'episodes.csv'), COLUMNS, rows)


def test_the_table_has_a_row_per_group_with_per_seed_counts(tmp_path):
    spec = one_group_spec(tmp_path, 'the default', [1, 2, 3])
    for seed, endings in ((1, 'wwsspp'), (2, 'wwssss')):
        run = str(tmp_path / 'runs' / ('a_seed%d' % seed))
        write_run(run, [1.0] * 6, 0)
        write_endings(run, endings)
    text = endings_markdown(spec, first=2)
    assert '| the default | 4 (4, 4) | 3.0 (2.0, 4.0) | 1.0 (2.0, 0.0) | 0.0 (0.0, 0.0) |' \
        in text
    assert '- a: seed 3 missing (no run folder)' in text
