"""`make run` (scripts/run.sh) through the real stack: its exit code says how the run ended,
a failed node's error is what the user sees last, a normal end reads as one, bad make
variables are named, and a hard kill of the learner loses no finished episode.

Run by scripts/run_tests.sh (pytest, needs the built workspace, no roscore: each run.sh
starts its own master on a free port).
"""

import csv
import os
import signal
import subprocess
import time

import pytest
from script_process import ROOT, script_env, start_script
from script_process import finish as finish_script

TIMEOUT = 300.0


@pytest.fixture
def env(tmp_path):
    return script_env(tmp_path)


def start(env, **variables):
    return start_script('scripts/run.sh', env, **variables)


def finish(proc, timeout=TIMEOUT):
    return finish_script(proc, timeout)


def run(env, **variables):
    return finish(start(env, **variables))


def rows(env, name):
    path = os.path.join(env['RUNS_ROOT'], name, 'episodes.csv')
    if not os.path.exists(path):
        return []
    with open(path) as stream:
        return list(csv.DictReader(stream))


def descendant(pid, marker):
    """The pid of a process below `pid` whose command line holds `marker`."""
    children = {}
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open('/proc/%s/stat' % entry) as stream:
                    ppid = int(stream.read().rsplit(')', 1)[1].split()[1])
                with open('/proc/%s/cmdline' % entry) as stream:
                    cmdline = stream.read()
            except OSError:
                continue
            children.setdefault(ppid, []).append((int(entry), cmdline))
    todo = [pid]
    while todo:
        for child, cmdline in children.get(todo.pop(), []):
            if marker in cmdline:
                return child
            todo.append(child)
    return None


@pytest.mark.parametrize('variables,named', [
    ({'EPISODES': '-1'}, 'EPISODES'), ({'SEED': '-5'}, 'SEED'), ({'RECORD': 'yes'}, 'RECORD'),
    # 0 is not "the config's episodes" (that is an empty EPISODES), and not a run.
    ({'EPISODES': '0'}, 'EPISODES'), ({'SEED': '1 2'}, 'SEED'),
    ({'RUN': '../../outside'}, 'RUN'), ({'RUN': '..'}, 'RUN'), ({'RUN': 'a/b'}, 'RUN'),
])
def test_a_bad_make_variable_is_named(env, variables, named):
    code, out = run(env, **variables)
    assert code == 2, out
    assert out.startswith('make run: %s must be' % named), out
    assert 'dqn.yaml' not in out
    # Refused before anything is written: no run folder, no launch.log, inside or outside.
    assert not os.path.exists(env['RUNS_ROOT']), os.listdir(env['RUNS_ROOT'])
    assert not os.path.exists(os.path.join(env['RUNS_ROOT'], '..', '..', 'outside'))


def make_run(env, *variables):
    """`make run VAR=value ...` as a caller types it, without rebuilding (`-o build`); not as
    a sub-make of `make test` (that one would print `make[1]:` and inherit its flags)."""
    env = {k: v for k, v in env.items() if k not in ('MAKELEVEL', 'MAKEFLAGS', 'MFLAGS')}
    proc = subprocess.Popen(['make', '--no-print-directory', '-o', 'build', 'run'] +
                            list(variables), cwd=ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    return finish(proc)


@pytest.mark.parametrize('variable,named', [
    ('SEED=1 2', 'SEED'), ('EPISODES=0', 'EPISODES'), ("RUN=it's; touch x/y", 'RUN'),
    ('RUN=../../outside', 'RUN'),
])
def test_make_passes_its_variables_quoted_and_exits_2_on_a_refusal(env, variable, named):
    code, out = make_run(env, variable)
    # make's own status for a failed recipe is 2, whatever run.sh exited with; its last line
    # names run.sh's code.
    assert code == 2, out
    lines = out.strip().splitlines()
    assert lines[-1].startswith('make: *** [') and lines[-1].endswith('run] Error 2'), lines
    assert lines[-2].startswith('make run: %s must be' % named), lines
    assert 'command not found' not in out
    assert not os.path.exists(os.path.join(ROOT, 'x'))
    assert not os.path.exists(env['RUNS_ROOT'])


def broken_world(tmp_path):
    """The track with a box of negative size: the learner reads its targets, the simulator
    refuses it, so the simulator is the node that fails whichever starts first."""
    with open(os.path.join(ROOT, 'config', 'worlds', 'track.yaml')) as stream:
        text = stream.read()
    bad = text.replace('size: [0.6, 0.6, 0.5]', 'size: [-0.6, 0.6, 0.5]', 1)
    assert bad != text
    world = tmp_path / 'broken_world.yaml'
    world.write_text(bad)
    return world


def test_a_required_node_failing_fails_make_run_with_its_error_last(env, tmp_path):
    world = broken_world(tmp_path)
    code, out = run(env, ALGO='dqn', RUN='broken', WORLD=str(world))
    assert code == 1, out[-3000:]
    last = out.strip().splitlines()[-3:]
    assert 'required node simulator' in last[0] and 'exited with code 1' in last[0], last
    assert 'broken_world.yaml' in last[-1] and '[FATAL]' in last[-1], last
    # The shutdown that follows is no error of its own: no traceback of an interrupted node.
    assert 'Traceback' not in out and 'KeyboardInterrupt' not in out, out[-3000:]


def test_make_run_exits_2_when_a_node_fails_and_names_run_sh_code(env, tmp_path):
    # README: run.sh exits 1 on a node failure; make turns any failed recipe into 2 and
    # prints run.sh's code after the node's error.
    world = broken_world(tmp_path)
    code, out = make_run(dict(env, WORLD=str(world)), 'ALGO=dqn', 'RUN=broken')
    assert code == 2, out[-3000:]
    last = out.strip().splitlines()[-2:]
    assert 'broken_world.yaml' in last[0] and '[FATAL]' in last[0], last
    assert last[1].startswith('make: *** [') and last[1].endswith('run] Error 1'), last


def test_a_node_roslaunch_cannot_start_ends_the_launch_instead_of_hanging(env, tmp_path):
    # roslaunch itself prints "cannot launch node of type ..." and runs on without the node.
    launch = tmp_path / 'ghost.launch'
    launch.write_text('<launch>\n  <node pkg="ekf_dqn_sim" type="no_such_node" name="ghost" '
                      'required="true"/>\n</launch>\n')
    port = env['ROS_MASTER_URI'].rsplit(':', 1)[1]
    done = subprocess.run(['/usr/bin/python3', 'scripts/roslaunch_checked.py', '--', '-p', port,
                           str(launch)], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=TIMEOUT)
    assert done.returncode == 1, done.stdout[-2000:] + done.stderr[-2000:]
    last = done.stderr.strip().splitlines()
    assert 'could not start a node of type ekf_dqn_sim/no_such_node' in done.stderr
    assert 'Cannot locate node of type [no_such_node]' in last[-1]


def test_a_normal_end_reads_as_one_and_a_hard_kill_loses_no_episode(env):
    # A clean one-episode run: exit 0, no red "REQUIRED process has died" banner.
    code, out = run(env, ALGO='dqn', RUN='one', EPISODES='1')
    assert code == 0, out[-3000:]
    assert 'REQUIRED process' not in out and '[learner-' in out and 'finished' in out
    assert len(rows(env, 'one')) == 1
    # SIGKILL of the learner after 2 episodes: make run fails, the report counts them, and
    # the same make run resumes with every finished episode kept. Early DQN episodes last
    # 20-90 ticks, so the run is long enough that a test process starved by the other tests
    # running beside it still finds it alive (with 6 episodes it once did not).
    episodes = 20
    proc = start(env, ALGO='dqn', RUN='killed', EPISODES=str(episodes))
    deadline = time.monotonic() + TIMEOUT
    while len(rows(env, 'killed')) < 2 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    learner = descendant(proc.pid, '__name:=learner')
    assert proc.poll() is None, 'the run ended before the kill'
    assert learner is not None, 'no learner process below run.sh'
    os.kill(learner, signal.SIGKILL)
    code, out = finish(proc)
    kept = rows(env, 'killed')
    assert code == 1 and len(kept) >= 2, out[-3000:]
    assert 'before its first episode' not in out
    assert '%d finished episodes' % len(kept) in out, out[-3000:]
    assert len(kept) < episodes, 'the kill came after the last episode'
    code, out = run(env, ALGO='dqn', RUN='killed', EPISODES=str(episodes))
    assert code == 0, out[-3000:]
    assert 'resuming the unfinished run' in out
    final = rows(env, 'killed')
    assert [int(r['episode']) for r in final] == list(range(episodes))
    wall = ('wall_s', 'steps_per_s')
    assert [{k: v for k, v in r.items() if k not in wall} for r in final[:len(kept)]] == \
        [{k: v for k, v in r.items() if k not in wall} for r in kept]
