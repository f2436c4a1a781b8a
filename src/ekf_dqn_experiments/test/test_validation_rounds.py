"""How steady validation rounds are, per group, from synthetic run folders."""

import os
import subprocess
import sys

from ekf_dqn_experiments.validation_rounds import round_stability, rounds_markdown
from test_run_results import one_group_spec, write_csv, write_run


def test_changes_late_mean_and_the_selected_round():
    rounds = [(50, 4, 20, False), (60, 12, 20, False), (70, 10, 20, True), (80, 13, 20, False)]
    s = round_stability(rounds, first=60)
    assert s['mean_change'] == (8 + 2 + 3) / 3 and s['max_change'] == 8
    assert s['late_mean'] == (12 + 10 + 13) / 3 and s['selected'] == 70 and s['episodes'] == 20
    one = round_stability([(50, 4, 10, True)], first=100)
    assert one['mean_change'] is None and one['late_mean'] is None and one['selected'] == 50


def write_rounds(run_dir, scores, selected):
    rows = [[50 + 10 * i, 20, score, 1.0, 2.0, int(i == selected)]
            for i, score in enumerate(scores)]
    write_csv(os.path.join(run_dir, 'validation.csv'),
              ('episodes_done', 'episodes', 'successes', 'mean_return',
               'mean_targets_reached', 'selected'), rows)


def test_the_table_has_a_row_per_group_with_per_seed_values(tmp_path):
    spec = one_group_spec(tmp_path, 'the recipe', [1, 2, 3])
    for seed, scores, selected in ((1, [4, 12, 10], 1), (2, [6, 6, 16], 2)):
        run = str(tmp_path / 'runs' / ('a_seed%d' % seed))
        write_run(run, [1.0] * 6, 0)
        write_rounds(run, scores, selected)
    text = rounds_markdown(spec, first=60)
    assert 'successes out of 20 greedy episodes a round' in text
    assert '| the recipe | 2 | 5.00 (5.00, 5.00) | 9 (8, 10) | 11.0 (11.0, 11.0) | 60, 70 |' \
        in text
    assert '- a: seed 3 missing (no run folder)' in text


SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'scripts',
                      'validation_rounds.py')


def run_script(*args):
    return subprocess.run([sys.executable, SCRIPT] + list(args), capture_output=True,
                          text=True)


def test_the_script_writes_the_table_and_says_why_it_cannot(tmp_path):
    one_group_spec(tmp_path, 'the recipe', [1])
    spec = str(tmp_path / 'spec.yaml')
    nothing = run_script(spec, '--root', str(tmp_path))
    assert nothing.returncode == 1 and 'no finished run' in nothing.stderr
    run = str(tmp_path / 'runs' / 'a_seed1')
    write_run(run, [1.0] * 6, 0)
    write_rounds(run, [4, 12], 1)
    done = run_script(spec, '--root', str(tmp_path), '--from', '0')
    assert done.returncode == 0, done.stderr
    text = (tmp_path / 'results' / 'validation_rounds.md').read_text()
    assert text.startswith('# How steady the validation rounds are: spec.yaml')
    assert '| the recipe | 1 | 8.00 (8.00) | 8 (8) | 8.0 (8.0) | 60 |' in text
    bad = run_script(str(tmp_path / 'missing.yaml'), '--root', str(tmp_path))
    assert bad.returncode == 2 and bad.stderr.startswith('validation_rounds: ')
