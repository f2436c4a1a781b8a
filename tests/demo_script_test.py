"""`make demo` (scripts/demo.sh) through the real stack: a short headless demo ends by
itself with its bag closed and its report written, Ctrl-C ends one the same way, and bad
variables are refused by name before anything starts.

Run by scripts/run_tests.sh (pytest, needs the built workspace, no roscore: each demo.sh
starts its own master on a free port). The demos run at 4x real time to keep this short.
"""

import csv
import json
import os
import signal
import time

import pytest
from script_process import script_env, start_script
from script_process import finish as finish_script

TIMEOUT = 300.0  # wall s, a failure guard


@pytest.fixture
def env(tmp_path):
    return script_env(tmp_path, RTF='4')


def start(env, **variables):
    return start_script('scripts/demo.sh', env, **variables)


def finish(proc, timeout=TIMEOUT):
    return finish_script(proc, timeout)


def folder(env, name='demo'):
    return os.path.join(env['RUNS_ROOT'], name)


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as stream:
        return list(csv.DictReader(stream))


def assert_closed_bag_and_report(run):
    assert os.path.isfile(os.path.join(run, 'run.bag'))
    assert not os.path.exists(os.path.join(run, 'run.bag.active'))
    with open(os.path.join(run, 'report', 'report.json')) as stream:
        report = json.load(stream)
    with open(os.path.join(run, 'report', 'index.html')) as stream:
        assert '<img' in stream.read()
    return report


def test_a_short_demo_ends_by_itself_with_its_bag_and_report(env):
    code, out = finish(start(env, DURATION='1'))
    run = folder(env)
    assert code == 0, out[-3000:]
    episodes = rows(os.path.join(run, 'episodes.csv'))
    assert len(episodes) == 1, out[-3000:]  # the episode running at 1 s ends, no other starts
    assert float(episodes[0]['epsilon']) == 0.0  # greedy
    with open(os.path.join(run, 'summary.json')) as stream:
        summary = json.load(stream)
    assert summary['mode'] == 'demo' and summary['status'] == 'completed'
    assert summary['env']['commands_sent'] == int(episodes[0]['steps'])
    report = assert_closed_bag_and_report(run)
    assert [e['episode'] for e in report['episodes']] == [0]
    assert 'report:' in out and 'episodes:        1 finished' in out


def test_ctrl_c_ends_a_demo_with_its_bag_closed_and_its_report_written(env):
    proc = start(env, DURATION='0')
    csv_path = os.path.join(folder(env), 'episodes.csv')
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline and proc.poll() is None and len(rows(csv_path)) < 1:
        time.sleep(0.2)
    assert proc.poll() is None, 'the demo ended before Ctrl-C'
    time.sleep(2.0)  # into the second episode, which Ctrl-C cuts
    os.killpg(proc.pid, signal.SIGINT)  # what a terminal does: the whole process group
    code, out = finish(proc)
    assert code == 0, out[-3000:]
    with open(os.path.join(folder(env), 'summary.json')) as stream:
        assert json.load(stream)['status'] == 'interrupted'
    report = assert_closed_bag_and_report(folder(env))
    assert len(report['episodes']) == len(rows(csv_path)) >= 1


@pytest.mark.parametrize('variables,message', [
    ({'DURATION': '-3'}, 'DURATION must be a number'),
    ({'DURATION': 'soon'}, 'DURATION must be a number'),
    ({'RTF': '0'}, 'RTF must be a number > 0'),
    ({'SEED': 'x'}, 'SEED must be a whole number'),
    ({'RVIZ': 'yes'}, 'RVIZ must be 0 or 1'),
    ({'RUN': 'a/b'}, 'RUN must be a folder name'),
    ({'POLICY': 'no/such/policy.pt'}, 'POLICY: no file no/such/policy.pt'),
    ({'WORLD': 'no_world.yaml'}, 'WORLD: no file no_world.yaml'),
])
def test_bad_variables_are_refused_by_name(env, variables, message):
    code, out = finish(start(env, **variables), timeout=60)
    assert code == 2 and message in out, out
    assert not os.path.exists(env['RUNS_ROOT'])


def test_a_training_run_folder_is_never_a_demo_folder(env):
    run = folder(env, 'trained')
    os.makedirs(os.path.join(run, 'checkpoints'))
    with open(os.path.join(run, 'checkpoints', 'final.pt'), 'w') as stream:
        stream.write('x')
    code, out = finish(start(env, RUN='trained'), timeout=60)
    assert code == 2 and 'holds a training run' in out, out
    assert os.listdir(run) == ['checkpoints']
