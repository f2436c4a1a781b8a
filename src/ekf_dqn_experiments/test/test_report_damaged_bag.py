"""The run report on bags that are not whole (tests/fixtures/report_run, damaged on purpose):
a bag that lacks a topic, one whose recording was cut short or whose writer died mid-chunk,
one with no complete chunk and a file that is not a bag; `make report` on such runs."""

import json
import os
import subprocess
import sys

import pytest

from report_fixture import Page, copy_run, report, rewrite_without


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
