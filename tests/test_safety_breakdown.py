"""scripts/safety_breakdown.py: the node's reasons reduced to the categories its tables
count, and the run-by-run table with each run's median minimum separation."""

import collections
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
import safety_breakdown  # noqa: E402


def test_reasons_fall_into_categories():
    d = safety_breakdown.decision
    assert d('clear') == 'clear'
    assert d('released') == 'clear'
    assert d('slowed for person 3') == 'slowed, person'
    assert d('turning in place, away from sonar return 7') == 'turning in place, sonar return'
    assert d('turning away from the blank view ahead') == 'turning away, blank view'
    assert d('turning away from person 80 (held)') == 'turning away, person'
    # One fail-safe category whatever the age of the last frame.
    assert d('no frame for 1.50 s') == d('no frame for 27.00 s') == 'fail-safe: no frame'
    assert d('bad frame: no valid depth pixel') == 'fail-safe: bad frame: no valid depth pixel'


def test_sectors_split_by_the_camera_view():
    assert safety_breakdown.sector(10.0) == 'front'
    assert safety_breakdown.sector(-90.0) == 'side'
    assert safety_breakdown.sector(170.0) == 'back'


def test_run_table_counts_outcomes_and_reads_the_median_separation(tmp_path):
    run = tmp_path / 'track_seed1' / 'safety_on'
    run.mkdir(parents=True)
    (run / 'eval_episodes.csv').write_text(
        'episode,min_person_separation\n0,0.30\n1,0.00\n2,0.06\n')
    episodes = [{'outcome': o, 'ticks': collections.Counter(), 'contact': None}
                for o in ('timeout', 'timeout', 'success')]
    table = safety_breakdown.run_table([(str(run), episodes), (str(tmp_path / 'none'), [])])
    header, _, first, second = table.splitlines()
    assert header.split(' | ')[2:6] == ['person contact', 'success', 'timeout', 'wall collision']
    assert first.endswith('| 3 | 0 | 1 | 2 | 0 | 0.06 |')
    assert second.endswith('| 0 | 0 | 0 | 0 | 0 | - |')


def test_held_fail_safe_episodes_are_counted():
    held = collections.Counter({'fail-safe: no frame': 12, 'clear': 3})
    brief = collections.Counter({'fail-safe: no frame': 2, 'clear': 30})
    episodes = [{'outcome': 'timeout', 'ticks': held, 'contact': None},
                {'outcome': 'timeout', 'ticks': brief, 'contact': None}]
    row = safety_breakdown.table(episodes).splitlines()[2]
    assert row.startswith('| timeout | 2 | 47 | 1 |')
