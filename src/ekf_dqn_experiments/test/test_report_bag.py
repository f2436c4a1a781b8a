"""The run report on a short recorded run (tests/fixtures/report_run: 3 episodes of
EKF-DQN(1) with the safety node on the people track): what it writes, that its numbers are
episodes.csv's, and what it does with a bag that lacks a topic or was cut short."""

import csv
import json
import os
import subprocess
import sys
from html.parser import HTMLParser

import matplotlib.image
import pytest

from report_fixture import copy_run, report, rewrite_without
from ekf_dqn_experiments.html_page import termination


class Page(HTMLParser):
    """The tables (lists of rows of cell texts) and image sources of index.html."""

    def __init__(self, path):
        super().__init__()
        self.tables, self.images, self._row, self._cell = [], [], None, None
        with open(path, encoding='utf-8') as stream:
            self.text = stream.read()
        self.feed(self.text)

    def handle_starttag(self, tag, attrs):
        if tag == 'table':
            self.tables.append([])
        elif tag == 'tr':
            self._row = []
        elif tag in ('td', 'th'):
            self._cell = ''
        elif tag == 'img':
            self.images.append(dict(attrs)['src'])

    def handle_endtag(self, tag):
        if tag in ('td', 'th'):
            self._row.append(self._cell.strip())
            self._cell = None
        elif tag == 'tr':
            self.tables[-1].append(self._row)

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data

    def table(self, first_header):
        return next(t for t in self.tables if t[0][0] == first_header)

    def facts(self, index):
        """The what/value tables: 0 the run's, 1.. the drawn episodes'."""
        return [dict(t[1:]) for t in self.tables if t[0] == ['what', 'value']][index]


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


@pytest.mark.parametrize('topic,still_drawn,not_drawn', [
    ('gps/fix', ['map', 'errors', 'nees'], []),
    ('ground_truth/odom', ['map'], ['errors', 'nees']),
    ('ekf/prediction', ['map', 'errors', 'nees'], []),
])
def test_a_bag_missing_a_topic_says_which_and_draws_the_rest(tmp_path, topic, still_drawn,
                                                             not_drawn):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    rewrite_without(os.path.join(run, 'run.bag'), os.path.join(run, 'cut.bag'), topic)
    os.replace(os.path.join(run, 'cut.bag'), bag)
    code, _, err = report(bag, '--episodes', '0')
    assert code == 0, err
    assert 'topic %s is not in the bag' % topic in err
    page = Page(os.path.join(run, 'report', 'index.html'))
    assert 'topic %s is not in the bag' % topic in page.text
    kinds = {src.split('_episode_')[0] for src in page.images if '_episode_' in src}
    assert set(still_drawn) <= kinds and not set(not_drawn) & kinds
    for src in page.images:
        assert os.path.isfile(os.path.join(run, 'report', src))


def test_a_bag_without_mission_status_still_gives_the_table_and_the_score_curve(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    rewrite_without(bag, os.path.join(run, 'cut.bag'), 'mission/status')
    os.replace(os.path.join(run, 'cut.bag'), bag)
    code, _, err = report(bag)
    assert code == 0, err
    page = Page(os.path.join(run, 'report', 'index.html'))
    assert 'topic mission/status is not in the bag' in page.text
    assert 'no episode of episodes.csv is in the bag' in page.text
    assert page.images == ['scores.png'] and len(page.table('episode')) == 4


def test_a_truncated_bag_is_read_up_to_the_cut_with_a_warning(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    full = os.path.getsize(bag)
    cut = int(full * 0.6)
    # What `kill -9` of the recorder leaves: the index at the end of the file is missing.
    with open(bag, 'r+b') as stream:
        stream.truncate(cut)
    code, _, err = report(bag)
    assert code == 0, err
    assert 'has no index (its recording was cut short)' in err
    assert 'of %d' % cut in err
    assert os.path.getsize(bag) == cut  # the bag itself is never repaired in place
    with open(os.path.join(run, 'report', 'report.json')) as stream:
        written = json.load(stream)
    drawn = [e['episode'] for e in written['episodes']]
    # 60 % of the bag holds the first episode (83 of 151 ticks) but not the last.
    assert 0 in drawn and 2 not in drawn
    assert any('has no index' in n for n in written['notes'])
    page = Page(os.path.join(run, 'report', 'index.html'))
    for src in page.images:
        assert os.path.isfile(os.path.join(run, 'report', src))


KILLED_WRITER = """
import os, sys, rosbag
with rosbag.Bag(sys.argv[1]) as bag_in:
    out = rosbag.Bag(sys.argv[2], 'w', compression=rosbag.Compression.LZ4,
                     chunk_threshold=8 * 1024)
    for i, (topic, message, stamp) in enumerate(bag_in.read_messages()):
        out.write(topic, message, stamp)
        if i == int(sys.argv[3]):
            out._file.flush()
            os._exit(0)  # as a SIGKILL: no index, the chunk being written left open
"""


def test_a_bag_whose_writer_died_mid_chunk_is_read_to_its_last_whole_chunk(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    subprocess.run([sys.executable, '-c', KILLED_WRITER, bag, bag + '.active', '1050'],
                   check=True)
    os.replace(bag + '.active', bag)
    code, _, err = report(bag)
    assert code == 0, err
    assert 'has no index (its recording was cut short)' in err
    with open(os.path.join(run, 'report', 'report.json')) as stream:
        drawn = [e['episode'] for e in json.load(stream)['episodes']]
    # 1050 of 1204 messages (about 8 a tick): the first two episodes (ticks 0-119 of
    # 151) are whole, the third is not.
    assert drawn == [0, 1]


def test_a_bag_cut_before_its_first_chunk_is_refused_by_name(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    with open(bag, 'r+b') as stream:
        stream.truncate(5000)
    code, _, err = report(bag)
    assert code == 2
    assert 'run.bag: no index and no complete chunk' in err


def test_not_a_bag_is_refused_by_name(tmp_path):
    run = copy_run(tmp_path / 'run')
    bag = os.path.join(run, 'run.bag')
    with open(bag, 'w') as stream:
        stream.write('not a bag\n')
    code, _, err = report(bag)
    assert code == 2 and 'run.bag: not a readable rosbag' in err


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


def make_report(runs_root, name):
    proc = subprocess.run(['make', '--no-print-directory', 'report', 'RUN=' + name],
                          cwd=os.path.dirname(os.path.dirname(os.path.dirname(
                              os.path.dirname(os.path.abspath(__file__))))),
                          env=dict(os.environ, RUNS_ROOT=str(runs_root)),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc.returncode, proc.stdout, proc.stderr


def test_make_report_refuses_a_missing_run_or_bag_by_name(tmp_path):
    code, _, err = make_report(tmp_path, '')
    assert code == 2 and 'make report: give RUN=' in err
    code, _, err = make_report(tmp_path, 'no "such" run')
    assert code == 2 and 'make report: no run folder %s/no "such" run' % tmp_path in err
    (tmp_path / 'bagless').mkdir()
    code, _, err = make_report(tmp_path, 'bagless')
    assert code == 2 and 'bagless has no run.bag' in err


def test_make_report_reads_the_active_bag_a_killed_recorder_leaves(tmp_path):
    run = copy_run(tmp_path / 'killed')
    bag = os.path.join(run, 'run.bag')
    with open(bag, 'r+b') as stream:
        stream.truncate(int(os.path.getsize(bag) * 0.6))
    os.replace(bag, bag + '.active')
    code, out, err = make_report(tmp_path, 'killed')
    assert code == 0, err
    assert 'has no run.bag but run.bag.active' in err and 'has no index' in err
    assert os.path.isfile(os.path.join(run, 'report', 'index.html'))
