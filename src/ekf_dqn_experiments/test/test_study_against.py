"""A study's groups against its baseline, seed by seed, from synthetic run folders."""

import os

import pytest
import yaml

from ekf_dqn_experiments.study_against import against_data, against_markdown
from ekf_dqn_experiments.sweep import load_spec
from test_run_results import write_run

EARLY = [0.0] * 20 + [10.0] * 80   # MA20 first >= 7 at episode 34: by episode 60
LATE = [0.0] * 60 + [10.0] * 40    # at episode 74: not by 60


def spec_with(tmp_path, runs):
    """A spec of groups 'base' and 'new' on seeds 1-4; runs: {(group, seed): (returns,
    training successes of 100, greedy successes of 20)}."""
    os.makedirs(tmp_path / 'config' / 'learner')
    for name in ('base', 'new'):
        (tmp_path / 'config' / 'learner' / (name + '.yaml')).write_text('algorithm: x\n')
    os.makedirs(tmp_path / 'config' / 'tasks' / 'default')
    groups = [{'name': name, 'label': 'the ' + name, 'algo': name, 'task': 'default',
               'seeds': [1, 2, 3, 4]} for name in ('base', 'new')]
    (tmp_path / 'spec.yaml').write_text(yaml.safe_dump(
        {'runs_root': 'runs', 'results': 'results', 'groups': groups}))
    for (group, seed), (returns, successes, greedy) in runs.items():
        write_run(str(tmp_path / 'runs' / ('%s_seed%d' % (group, seed))), returns, successes,
                  greedy=greedy)
    return load_spec(str(tmp_path / 'spec.yaml'), str(tmp_path))


def test_counts_bars_and_tests_the_difference_on_the_seeds_both_finished(tmp_path):
    spec = spec_with(tmp_path, {
        ('base', 1): (EARLY, 40, 20), ('base', 2): (LATE, 55, 18), ('base', 3): (EARLY, 45, 19),
        ('new', 1): (EARLY, 60, 20), ('new', 2): (EARLY, 70, 19), ('new', 3): (LATE, 50, 20),
        ('new', 4): (EARLY, 90, 20)})   # seed 4 has no baseline run: left out
    base, new = against_data(spec, 'base')
    assert base['name'] == 'base' and 'difference' not in base
    assert base['bars'] == {'training': 1, 'ma20': 2, 'greedy': 2}
    assert new['seeds'] == 3 and new['bars'] == {'training': 3, 'ma20': 2, 'greedy': 3}
    assert new['difference'] == pytest.approx((20 + 15 + 5) / 3.0)
    assert new['paired_t'] > 0 and 0 < new['paired_p'] < 1
    assert new['interval'][0] <= new['difference'] <= new['interval'][1]
    text = against_markdown(spec, 'base')
    assert '| the base | 3 | 1 of 3 | 2 of 3 | 2 of 3 | — | — | — | — | — |' in text
    assert '| the new | 3 | 3 of 3 | 2 of 3 | 3 of 3 | 13.3 | ' in text


def test_the_baseline_comes_first_and_no_test_is_made_on_one_seed(tmp_path):
    spec = spec_with(tmp_path, {('base', 1): (EARLY, 40, 20), ('new', 1): (EARLY, 60, 20)})
    rows = against_data(spec, 'new')
    assert [r['name'] for r in rows] == ['new', 'base']
    assert rows[1]['seeds'] == 1 and 'paired_p' not in rows[1]
