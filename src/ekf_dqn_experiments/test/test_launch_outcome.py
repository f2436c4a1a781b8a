"""roslaunch's console output -> the launch's exit code and the failed node's error."""
import importlib.util
import json
import os

from ekf_dqn_experiments.launch_outcome import LaunchWatcher, explain_log

RED, RESET = '\x1b[31m', '\x1b[0m'
RULE = '=' * 80


def banner(name, description):
    return ['%s%sREQUIRED process [%s] has died!\n' % (RED, RULE, name), description + '\n',
            'log file: /root/.ros/log/x/%s*.log\n' % name, 'Initiating shutdown!\n',
            RULE + RESET + '\n']


SHUTDOWN = ['[ekf-3] killing on exit\n', '[simulator-2] killing on exit\n',
            '[learner-4] killing on exit\n', '... shutting down processing monitor complete\n']
CLEAN = 'process has finished cleanly'
SIM_FATAL = '\x1b[31m[FATAL] [1797384619.70]: simulator: bad.yaml: key \'room\': missing\x1b[0m'


def watch(lines):
    watcher = LaunchWatcher()
    shown = []
    for line in lines:
        shown += watcher.feed(line)
    return watcher, shown + watcher.finish()


def test_the_learners_clean_end_is_a_normal_end():
    watcher, shown = watch(['episode 1/1 return 0.5\n'] + banner('learner-4', CLEAN) + SHUTDOWN)
    assert watcher.exit_code() == 0 and watcher.explanation() == []
    assert not any('REQUIRED' in line for line in shown)
    assert '[learner-4] finished: stopping the other nodes\n' in shown


def test_a_required_node_exiting_1_fails_the_launch_with_its_error():
    died = 'process has died [pid 11583, exit code 1, cmd simulator_node __name:=simulator].'
    lines = ['[WARN] [1.0]: something earlier\n', SIM_FATAL + '\n'] + banner(
        'simulator-2', died) + SHUTDOWN + ['[ERROR] [2.0]: learner: waiting for sim/reset\n']
    watcher, shown = watch(lines)
    assert watcher.exit_code() == 1
    assert any('REQUIRED process [simulator-2]' in line for line in shown)  # kept
    explanation = watcher.explanation()
    assert explanation[0] == 'required node simulator-2 exited with code 1'
    # The node's own error, not what the others print while being shut down.
    assert "key 'room': missing" in explanation[-1]
    assert not any('waiting for sim/reset' in line for line in explanation)


def test_a_learner_failure_and_a_python_traceback():
    lines = ['Traceback (most recent call last):\n', '  File "x.py", line 1, in <module>\n',
             'ValueError: broken\n'] + banner(
        'learner-4', 'process has died [pid 9, exit code 1, cmd learner_node].')
    watcher, _ = watch(lines)
    assert watcher.exit_code() == 1 and watcher.explanation()[-1] == '  ValueError: broken'


def test_a_start_failure_ends_with_the_one_real_error_and_normalised_paths():
    # The simulator fails at start; roslaunch's SIGINT catches the learner still importing
    # (a KeyboardInterrupt traceback) and another node logged an error first.
    died = 'process has died [pid 11583, exit code 1, cmd simulator_node __name:=simulator].'
    fatal = ('\x1b[31m[FATAL] [1797384619.70]: simulator: /repo/launch/../config/worlds/'
             'track.yaml: key \'room\': missing\x1b[0m\n')
    interrupted = ['Traceback (most recent call last):\n',
                   '  File "/repo/src/learner_node", line 5, in <module>\n',
                   'KeyboardInterrupt\n']
    lines = interrupted + [fatal, '[ERROR] [1797384619.71]: ekf: waiting for /clock\n'] + \
        banner('simulator-2', died) + SHUTDOWN + interrupted
    watcher, shown = watch(lines)
    explanation = watcher.explanation()
    assert explanation[-1] == ("  [FATAL] [1797384619.70]: simulator: /repo/config/worlds/"
                               "track.yaml: key 'room': missing")
    assert not any('KeyboardInterrupt' in line for line in explanation)
    assert not any('/../' in line for line in shown)
    assert any('/repo/config/worlds/track.yaml' in line for line in shown)
    # Relative paths and URLs are left as they are.
    from ekf_dqn_experiments.launch_outcome import normalise_paths
    assert normalise_paths('../a and http://h/../b and /x/./y/../z') == \
        '../a and http://h/../b and /x/z'


def test_killed_learner_interrupted_learner_and_other_failures():
    killed, _ = watch(banner('learner-4', 'process has died [pid 9, exit code -9, cmd l].'))
    assert killed.exit_code() == 1
    stopped, _ = watch(banner('learner-4', 'process has died [pid 9, exit code 130, cmd l].'))
    assert stopped.exit_code() == 130
    other, _ = watch(['[recorder-5] process has died [pid 7, exit code 1, cmd record].\n']
                     + banner('learner-4', CLEAN))
    assert other.exit_code() == 1 and 'node recorder-5 exited with code 1' in other.explanation()
    ekf_ended, _ = watch(banner('ekf-3', CLEAN))
    assert ekf_ended.exit_code() == 1
    assert watch([])[0].exit_code() == 1  # no required node ended it: nothing says it worked
    assert watch([])[0].exit_code(interrupted=True) == 130
    assert watch(banner('learner-4', CLEAN))[0].exit_code(roslaunch_code=2) == 2
    bad_arg, _ = watch(["RLException: unused args [tsk] for include of [navigation.launch]\n"])
    assert bad_arg.explanation(roslaunch_code=1)[-1].startswith('  RLException: unused args')


def test_a_node_roslaunch_cannot_start_stops_the_launch_and_is_the_error():
    cannot = ('\x1b[31mERROR: cannot launch node of type [ekf_dqn_learning/learner_node]: '
              'Cannot locate node of type [learner_node] in package [ekf_dqn_learning]\x1b[0m\n')
    watcher, _ = watch(['... logging to /root/.ros/log/x/roslaunch.log\n',
                        '[simulator-2] started\n'])
    assert not watcher.should_stop
    watcher.feed(cannot)
    assert watcher.should_stop
    # Stopped by the watcher's SIGINT: the launch failed, it was not interrupted.
    for line in SHUTDOWN:
        watcher.feed(line)
    assert watcher.exit_code(roslaunch_code=0, interrupted=True) == 1
    lines = watcher.explanation(roslaunch_code=0, interrupted=True)
    assert 'ekf_dqn_learning/learner_node' in lines[0]
    assert 'Cannot locate node of type [learner_node]' in lines[-1]


def test_explain_log_reads_a_saved_log(tmp_path):
    path = tmp_path / 'launch.log'
    path.write_text(SIM_FATAL + '\n' + ''.join(banner(
        'simulator-2', 'process has died [pid 1, exit code 1, cmd s].')))
    assert explain_log(str(path))[0] == 'required node simulator-2 exited with code 1'
    assert explain_log(str(tmp_path / 'none.log')) == []
    # A log of several attempts (a resumed sweep run): only the last one is explained.
    with open(str(path), 'a') as stream:
        stream.write('... logging to /root/.ros/log/y/roslaunch-vm-1.log\n')
        stream.write(''.join(banner('ekf-3', 'process has died [pid 2, exit code 1, cmd e].')))
    assert explain_log(str(path))[0] == 'required node ekf-3 exited with code 1'


def load_run_report():
    path = os.path.join(os.path.dirname(__file__), '..', '..', '..', 'scripts', 'run_report.py')
    spec = importlib.util.spec_from_file_location('run_report', path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_run_report_of_a_summary_with_no_episode(tmp_path, capsys):
    summary = {'status': 'failed', 'episodes': 0, 'episodes_planned': 8, 'mean_return': None,
               'best_return': None, 'final_return_ma20': None, 'success_rate': None,
               'successes': 0, 'collisions': 0, 'timeouts': 0, 'steps_per_s': None,
               'wall_s': 0.0}
    (tmp_path / 'summary.json').write_text(json.dumps(summary))
    assert load_run_report().main(str(tmp_path)) == 1
    assert 'reward average:  n/a' in capsys.readouterr().out


def test_run_report_of_a_killed_run_counts_its_episodes(tmp_path, capsys):
    (tmp_path / 'episodes.csv').write_text('episode,steps\n0,10\n1,12\n2,9\n')
    (tmp_path / 'checkpoints').mkdir()
    (tmp_path / 'checkpoints' / 'checkpoint_000003.pt').write_text('')
    assert load_run_report().main(str(tmp_path)) == 1
    out = capsys.readouterr().out
    assert 'before its first episode' not in out
    assert '3 finished episodes' in out and 'checkpoint_000003.pt' in out
    empty = tmp_path / 'empty'
    empty.mkdir()
    load_run_report().main(str(empty))
    assert 'before its first episode' in capsys.readouterr().out
