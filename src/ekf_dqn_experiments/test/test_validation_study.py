"""The paired final-vs-selected report, from synthetic run folders."""

import os

import yaml

from ekf_dqn_experiments.sweep import load_spec
from ekf_dqn_experiments.validation_study import (paired_seeds, paired_summary,
                                                  validation_study_markdown)
from test_run_results import write_csv, write_run

# seed -> (greedy successes of 20: final, selected; the selected round; training successes)
SEEDS = {100: (6, 20, 30, 10), 101: (20, 20, 40, 12), 102: (19, 17, 20, 8)}


def make_study(root, same_training=True, twenty=False):
    os.makedirs(root / 'config' / 'learner' / 'study')
    for name in ('ekf_dqn_p1.yaml', 'study/select_by_validation.yaml'):
        (root / 'config' / 'learner' / name).write_text('algorithm: x\n')
    os.makedirs(root / 'config' / 'tasks' / 'default')
    groups = [{'name': 'final', 'algo': 'ekf_dqn_p1', 'task': 'default', 'seeds': list(SEEDS)},
              {'name': 'selected', 'algo': 'study/select_by_validation', 'task': 'default',
               'seeds': list(SEEDS)}]
    if twenty:
        groups.append(dict(groups[1], name='selected_20', label='twenty a round'))
    (root / 'spec.yaml').write_text(yaml.safe_dump(
        {'runs_root': 'runs', 'results': 'results', 'eval_episodes': 20, 'groups': groups}))
    for seed, (final, selected, chosen, successes) in SEEDS.items():
        returns = [float(i % 7) for i in range(40)]
        write_run(str(root / 'runs' / ('final_seed%d' % seed)), returns, successes,
                  greedy=final)
        if not same_training and seed == 101:
            returns[5] += 1.0
        for name in ('selected', 'selected_20') if twenty else ('selected',):
            write_selected(root / 'runs' / ('%s_seed%d' % (name, seed)), returns, successes,
                           selected, chosen)
    return load_spec(str(root / 'spec.yaml'), str(root))


def write_selected(run, returns, successes, selected, chosen):
    write_run(str(run), returns, successes, greedy=selected)
    write_csv(str(run / 'validation.csv'), ('episodes_done', 'episodes', 'successes',
                                            'mean_return', 'mean_targets_reached', 'selected'),
              [[done, 10, 10 if done == chosen else 4, 5.0, 2.0, int(done == chosen)]
               for done in (20, 30, 40)])


def test_seeds_are_paired_with_their_selected_round_and_training_check(tmp_path):
    rows = paired_seeds(make_study(tmp_path), 'final', 'selected')
    assert [r['seed'] for r in rows] == [100, 101, 102]
    assert [(r['final_greedy'], r['selected_greedy']) for r in rows] == \
        [(30.0, 100.0), (100.0, 100.0), (95.0, 85.0)]
    assert [r['selected_round'] for r in rows] == [30, 40, 20]
    assert rows[0]['rounds'] == [(20, 4, 10), (30, 10, 10), (40, 4, 10)]
    assert all(r['same_training'] for r in rows)
    summary = paired_summary(rows)
    assert summary['final_reliable'] == 2 and summary['selected_reliable'] == 2
    assert abs(summary['diff_mean'] - 20.0) < 1e-9 and 'p' in summary


def test_a_seed_whose_training_differs_is_flagged(tmp_path):
    spec = make_study(tmp_path, same_training=False)
    rows = paired_seeds(spec, 'final', 'selected')
    assert [r['same_training'] for r in rows] == [True, False, True]
    text = validation_study_markdown(spec)
    assert '| 101 |' in text and '**no**' in text and '2 of 3 seeds' in text


def test_a_second_selection_is_compared_with_the_final_and_the_first(tmp_path):
    text = validation_study_markdown(make_study(tmp_path, twenty=True))
    assert '## twenty a round' in text
    assert 'selected_20 minus selected: +0.0 points' in text
    assert text.count('| 100 | 25.0 |') == 2
