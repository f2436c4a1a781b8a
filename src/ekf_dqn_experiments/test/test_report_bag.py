"""The run report on a short recorded run (tests/fixtures/report_run: 3 episodes of
EKF-DQN(1) with the safety node on the people track): what it writes and that its numbers
are episodes.csv's. Damaged bags: test_report_damaged_bag.py."""

import csv
import json
import os
import subprocess
import sys

import matplotlib.image
import pytest

from report_fixture import Page, copy_run, report
from ekf_dqn_experiments.html_page import termination


@pytest.fixture(scope='module')
def written(tmp_path_factory):
    run = copy_run(tmp_path_factory.mktemp('report') / 'report_run')
    code, out, err = report(os.path.join(run, 'run.bag'))
    assert code == 0, err
    with open(os.path.join(run, 'episodes.csv'), newline='') as stream:
        rows = list(csv.DictReader(stream))
    return run, os.path.join(run, 'report'), rows, out, err


def test_the_report_draws_first_best_and_last_and_every_figure_exists(written):
    _, folder, rows, out, _ = written
    best = max(rows, key=lambda r: float(r['return']))['episode']
    with open(os.path.join(folder, 'report.json')) as stream:
        drawn = [e['episode'] for e in json.load(stream)['episodes']]
    assert drawn == sorted({0, int(best), len(rows) - 1}, key=[0, int(best), len(rows) - 1].index)
    page = Page(os.path.join(folder, 'index.html'))
    expected = ['scores.png'] + ['%s_episode_%d.png' % (kind, n) for n in drawn
                                 for kind in ('map', 'errors', 'nees')]
    assert page.images == expected
    for name in expected:
        image = matplotlib.image.imread(os.path.join(folder, name))
        assert image.shape[0] > 100 and image.shape[1] > 100
    assert 'index.html' in out


def test_the_page_is_static_and_relative(written):
    page = Page(os.path.join(written[1], 'index.html'))
    assert '<script' not in page.text and 'http' not in page.text
    assert all(not os.path.isabs(src) and '/' not in src for src in page.images)


def test_the_episode_table_holds_the_numbers_of_episodes_csv(written):
    _, folder, rows, _, _ = written
    page = Page(os.path.join(folder, 'index.html'))
    table = page.table('episode')
    assert table[0][:7] == ['episode', 'steps', 'return', 'success', 'targets', 'termination',
                            'braked ticks']
    assert len(table) - 1 == len(rows)
    for cells, row in zip(table[1:], rows):
        assert cells[:7] == [row['episode'], row['steps'], '%.3f' % float(row['return']),
                             'yes' if row['success'] == '1' else 'no', row['targets_reached'],
                             termination(row), row['safety_braked_ticks']]
    returns = [float(r['return']) for r in rows]
    successes = sum(int(r['success']) for r in rows)
    assert ('%d episodes in episodes.csv, %d successes (%.1f %%), mean return %.3f, best %.3f.'
            % (len(rows), successes, 100.0 * successes / len(rows), sum(returns) / len(returns),
               max(returns))) in page.text


def test_each_drawn_episode_agrees_with_its_csv_row(written):
    _, folder, rows, _, _ = written
    page = Page(os.path.join(folder, 'index.html'))
    with open(os.path.join(folder, 'report.json')) as stream:
        drawn = [e['episode'] for e in json.load(stream)['episodes']]
    for i, n in enumerate(drawn):
        facts, row = page.facts(i + 1), rows[n]
        assert facts['steps'] == row['steps']
        assert facts['return'] == '%.3f' % float(row['return'])
        assert facts['braked ticks (episodes.csv)'] == row['safety_braked_ticks']
        # The bag's safety/status says the same as the learner's count.
        stopped = facts['ticks stopped / slowed by the safety node (bag)'].split(' / ')[0]
        assert stopped == row['safety_braked_ticks']
        contacts = int(row['collision']) + int(row['hit_person'])
        assert int(facts['contacts']) >= contacts
        assert float(facts['EKF position RMSE'].split()[0]) > 0.0


def test_a_complete_bag_gives_no_note_about_topics_or_cuts(written):
    _, folder, _, _, err = written
    with open(os.path.join(folder, 'report.json')) as stream:
        notes = json.load(stream)['notes']
    assert not [n for n in notes if 'topic' in n or 'index' in n], notes
    assert 'not in the bag' not in err


def test_bad_arguments_are_named(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    code, _, err = report(bag, '--episodes', '9')
    assert code == 2 and 'episode 9 is not in episodes.csv' in err
    code, _, err = report(os.path.join(run, 'missing.bag'))
    assert code == 2 and 'no bag file' in err
    os.remove(os.path.join(run, 'episodes.csv'))
    code, _, err = report(bag)
    assert code == 2 and 'no episodes.csv' in err


def test_chosen_episodes_are_drawn(tmp_path):
    run = copy_run(tmp_path / 'run')
    code, _, err = report(os.path.join(run, 'run.bag'), '--episodes', '1', '--out',
                          str(tmp_path / 'out'))
    assert code == 0, err
    assert [src for src in Page(str(tmp_path / 'out' / 'index.html')).images] == [
        'scores.png', 'map_episode_1.png', 'errors_episode_1.png', 'nees_episode_1.png']


def test_every_module_but_the_bag_reader_imports_without_ros():
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src')
    modules = [f[:-3] for f in os.listdir(os.path.join(src, 'ekf_dqn_experiments'))
               if f.endswith('.py') and f != '__init__.py']
    code = ('import sys\n'
            'sys.modules["rospy"] = None\nsys.modules["rosbag"] = None\n'
            + ''.join('import ekf_dqn_experiments.%s\n' % m for m in modules))
    learning = os.path.join(os.path.dirname(os.path.dirname(src)), 'ekf_dqn_learning', 'src')
    subprocess.run([sys.executable, '-c', code], check=True,
                   env=dict(os.environ, PYTHONPATH=src + os.pathsep + learning))
