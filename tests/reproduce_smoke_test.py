"""make reproduce in small, through the real stack: 2 algorithms x 2 seeds (3 and 10 episodes)
and EKF-DQN(0) (the filtered state, ekf/odom) x 1 seed, 2 ROS graphs at a time, then the
report; a second invocation runs nothing again. Then the same sweep on the Ray engine, on a
local Ray head of 2 CPUs: the same runs as the local engine's although one task's worker is
killed mid-run, and Ctrl-C on its driver keeps the checkpoint.

Run by scripts/run_tests.sh (pytest, needs the built workspace sourced, no roscore).
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
with open(os.path.join(ROOT, 'config', 'worlds', 'track.yaml')) as _world:
    WORLD_TARGETS = [t['center'] for t in yaml.safe_load(_world)['targets']]
SPEC = """runs_root: {runs}
results: {results}
eval_episodes: 2
groups:
  - {{name: dqn, label: DQN, algo: dqn, task: default, seeds: [7, 8], episodes: 3}}
  - {{name: ekf_dqn_p1, label: EKF-DQN, algo: ekf_dqn_p1, task: default, seeds: [7, 8],
     episodes: 10}}
  - {{name: ekf_dqn_p0, label: EKF-DQN(0), algo: ekf_dqn_p0, task: default, seeds: [7],
     episodes: 3}}
"""
EPISODES = {'dqn': 3, 'ekf_dqn_p1': 10, 'ekf_dqn_p0': 3}


def run(*args):
    return subprocess.run([sys.executable] + list(args), cwd=ROOT, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope='module')
def sweep(tmp_path_factory):
    tmp = tmp_path_factory.mktemp('reproduce')
    spec = tmp / 'spec.yaml'
    spec.write_text(SPEC.format(runs=tmp / 'runs', results=tmp / 'results'))
    first = run('scripts/experiments.py', str(spec), '--jobs', '2', '--first-port', '11611')
    return tmp, spec, first


def test_every_run_trains_and_evaluates_in_parallel(sweep):
    tmp, _, first = sweep
    assert first.returncode == 0, first.stdout[-3000:] + first.stderr[-3000:]
    assert '5 to do, 2 at a time' in first.stdout
    ports = {line.split()[-1] for line in first.stdout.splitlines() if ' on port ' in line}
    assert 1 <= len(ports) <= 2
    for name in ('dqn_seed7', 'dqn_seed8', 'ekf_dqn_p1_seed7', 'ekf_dqn_p1_seed8',
                 'ekf_dqn_p0_seed7'):
        folder = tmp / 'runs' / name
        summary = json.loads((folder / 'summary.json').read_text())
        evaluation = json.loads((folder / 'eval_summary.json').read_text())
        assert summary['status'] == 'completed' and summary['episodes'] == EPISODES[name[:-6]]
        assert evaluation['episodes'] == 2 and evaluation['greedy']
        assert (folder / 'eval_trajectory.csv').stat().st_size > 0
        # The learner takes the target positions from the world the simulator loads.
        config = yaml.safe_load((folder / 'config.yaml').read_text())
        assert config['features']['target_centres'] == WORLD_TARGETS
        assert config['run']['randomize_start'] and config['features']['target_relative']
        # ... and records the task it ran on, which a resume must match.
        environment = json.loads((folder / 'environment.json').read_text())
        assert environment['simulator/control_period'] == 0.5
        # The EKF's period is the simulator's: the parameter names it.
        assert environment['ekf/prediction/period'] == 'simulator/control_period'
        assert environment['world'] == 'track.yaml' and len(environment['world_sha256']) == 64
    p0 = yaml.safe_load((tmp / 'runs' / 'ekf_dqn_p0_seed7' / 'config.yaml').read_text())
    assert p0['features']['prediction_horizon'] == 0
    record = json.loads((tmp / 'runs' / 'sweep.json').read_text())
    assert record['runs'] == 5 and record['jobs'] == 2 and record['wall_s'] > 0
    assert record['complete'] and len(record['passes']) == 1


def deterministic_columns(path):
    """episodes.csv without its wall-clock columns."""
    lines = path.read_text().splitlines()
    header = lines[0].split(',')
    keep = [i for i, name in enumerate(header) if name not in ('wall_s', 'steps_per_s')]
    return [[row.split(',')[i] for i in keep] for row in lines]


def test_a_run_alone_equals_the_same_run_beside_another(sweep):
    tmp, _, _ = sweep
    alone = tmp / 'alone.yaml'
    alone.write_text(SPEC.format(runs=tmp / 'alone', results=tmp / 'alone_results').replace(
        'seeds: [7, 8]', 'seeds: [8]'))
    result = run('scripts/experiments.py', str(alone), '--jobs', '1', '--groups', 'ekf_dqn_p1',
                 '--first-port', '11611')
    assert result.returncode == 0, result.stdout + result.stderr
    parallel = deterministic_columns(tmp / 'runs' / 'ekf_dqn_p1_seed8' / 'episodes.csv')
    assert deterministic_columns(tmp / 'alone' / 'ekf_dqn_p1_seed8' / 'episodes.csv') == parallel
    # Another seed differs, so the equality above is not trivially true.
    assert deterministic_columns(tmp / 'runs' / 'ekf_dqn_p1_seed7' / 'episodes.csv') != parallel


def test_second_invocation_skips_finished_runs(sweep):
    tmp, spec, _ = sweep
    before = (tmp / 'runs' / 'dqn_seed7' / 'episodes.csv').stat().st_mtime_ns
    record = (tmp / 'runs' / 'sweep.json').read_text()
    again = run('scripts/experiments.py', str(spec), '--jobs', '2', '--first-port', '11611')
    assert again.returncode == 0, again.stdout + again.stderr
    assert '5 finished before, 0 to do' in again.stdout
    assert ' start ' not in again.stdout
    assert (tmp / 'runs' / 'dqn_seed7' / 'episodes.csv').stat().st_mtime_ns == before
    assert (tmp / 'runs' / 'sweep.json').read_text() == record   # the working pass's record


def test_report_writes_table_statistics_and_figures(sweep):
    tmp, spec, _ = sweep
    report = run('scripts/reproduce_report.py', str(spec))
    assert report.returncode == 0, report.stdout + report.stderr
    results = tmp / 'results'
    text = (results / 'reproduce.md').read_text()
    assert 'Table 2' in text and 'Welch' in text
    assert json.loads((results / 'table2.json').read_text())
    for figure in ('fig9_ekf_dqn_p1.png', 'fig10_ma20.png'):
        assert (results / figure).stat().st_size > 1000, figure
    # Figure 12 shows a successful greedy episode; 3 training episodes rarely give one.
    assert ((results / 'fig12_trajectory.png').exists()
            or 'no successful greedy episode' in text)
    assert 'qlearning' in text and 'missing' in text     # a group the spec lacks


# ----------------------------------------------------------------------- the Ray engine

RAY = os.path.join(ROOT, '.venv-ray', 'bin', 'ray')
RAY_GROUPS = 'dqn,ekf_dqn_p1'
VICTIM = 'ekf_dqn_p1_seed8'     # the run whose worker is killed: 10 episodes, time to do it


def free_port():
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


def checkpoints_held(folder):
    """Episode counts of the periodic checkpoints that reached the driver's copy."""
    return sorted(int(name[11:17]) for name in os.listdir(folder / 'checkpoints')
                  if name.startswith('checkpoint_')) if (folder / 'checkpoints').is_dir() else []


def sweep_process(args, log):
    return subprocess.Popen([sys.executable, 'scripts/experiments.py'] + args, cwd=ROOT,
                            stdout=log, stderr=subprocess.STDOUT,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


@pytest.fixture(scope='module')
def ray_head(tmp_path_factory):
    """A Ray head on a free port with 2 CPUs and its files in a temporary folder; its
    workers' ports kept out of the ROS masters' range."""
    if not os.path.isfile(RAY):
        pytest.skip('Ray is not installed here: `make deps-ray` installs it into .venv-ray')
    tmp = tmp_path_factory.mktemp('ray')
    port = free_port()
    log = open(tmp / 'head.log', 'w')
    head = subprocess.Popen([RAY, 'start', '--head', '--block', '--port', str(port),
                             '--num-cpus', '2', '--temp-dir', str(tmp / 'r'),
                             '--include-dashboard=false', '--disable-usage-stats',
                             '--min-worker-port', '21000', '--max-worker-port', '21999'],
                            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    status = None
    for _ in range(120):
        # A head turns Ray's token authentication on when a token exists (~/.ray); the CLI
        # then needs to be told, as ray_engine tells the sweep's driver.
        status = subprocess.run([RAY, 'status', '--address', '127.0.0.1:%d' % port],
                                capture_output=True, text=True, env=dict(
                                    os.environ, RAY_AUTH_MODE='token' if os.path.isfile(
                                        os.path.expanduser('~/.ray/auth_token')) else 'disabled'))
        if status.returncode == 0 or head.poll() is not None:
            break
        time.sleep(0.5)
    assert status.returncode == 0, (tmp / 'head.log').read_text()[-3000:]
    yield '127.0.0.1:%d' % port
    # `ray start --block` stops the cluster on a SIGTERM of its own: it drains the node
    # through the GCS server, then stops its processes (about 2 s). A SIGTERM to the whole
    # group would end the GCS server first and leave the drain waiting 30 s for it.
    head.send_signal(signal.SIGTERM)
    try:
        head.wait(timeout=30)
    except subprocess.TimeoutExpired:
        pass
    time.sleep(1)
    try:
        os.killpg(head.pid, signal.SIGKILL)       # whatever outlived its head
    except ProcessLookupError:
        pass
    head.wait()
    log.close()


@pytest.fixture(scope='module')
def ray_sweep(sweep, ray_head):
    """The local sweep's DQN and EKF-DQN runs again on Ray; the worker of VICTIM is killed
    (SIGKILL) once one of its checkpoints has reached the driver."""
    tmp = sweep[0]
    spec = tmp / 'ray_spec.yaml'
    spec.write_text(SPEC.format(runs=tmp / 'ray_runs', results=tmp / 'ray_results'))
    victim = tmp / 'ray_runs' / VICTIM
    killed = None
    with open(tmp / 'ray_sweep.log', 'w') as log:
        proc = sweep_process([str(spec), '--engine', 'ray', '--address', ray_head,
                              '--groups', RAY_GROUPS, '--first-port', '11631'], log)
        deadline = time.monotonic() + 600
        while proc.poll() is None and time.monotonic() < deadline:
            held = checkpoints_held(victim)
            if killed is None and held and not (victim / 'summary.json').exists():
                os.kill(json.loads((victim / 'ray_task.json').read_text())['pid'], signal.SIGKILL)
                killed = held[-1]
            time.sleep(0.05)
        if proc.poll() is None:
            proc.kill()
        proc.wait()
    return proc.returncode, (tmp / 'ray_sweep.log').read_text(), killed


def test_ray_engine_runs_what_the_local_engine_runs(sweep, ray_sweep):
    tmp = sweep[0]
    code, log, _ = ray_sweep
    assert code == 0, log[-4000:]
    assert 'on Ray (2 CPUs on 1 nodes)' in log
    for name in ('dqn_seed7', 'dqn_seed8', 'ekf_dqn_p1_seed7', 'ekf_dqn_p1_seed8'):
        for table in ('episodes.csv', 'eval_episodes.csv'):
            assert (deterministic_columns(tmp / 'ray_runs' / name / table)
                    == deterministic_columns(tmp / 'runs' / name / table)), (name, table)
        task = json.loads((tmp / 'ray_runs' / name / 'ray_task.json').read_text())
        assert task['todo'] in ('train', 'resume') and task['node']


def test_ray_worker_killed_mid_run_costs_at_most_its_episode(sweep, ray_sweep):
    tmp = sweep[0]
    code, log, killed = ray_sweep
    assert killed is not None, 'no checkpoint of %s reached the driver before it ended' % VICTIM
    assert '%s: its worker was lost' % VICTIM in log and 'attempt 2' in log, log[-4000:]
    task = json.loads((tmp / 'ray_runs' / VICTIM / 'ray_task.json').read_text())
    assert task['attempt'] == 2 and task['todo'] == 'resume'
    launch_log = (tmp / 'ray_runs' / VICTIM / 'launch.log').read_text()
    resumed = [int(line.split(' at episode ')[1].split()[0])
               for line in launch_log.splitlines() if line.startswith('resumed ')]
    # The retry starts from the newest checkpoint the driver held: the one seen before the
    # kill, or one that arrived in the moment between.
    assert len(resumed) == 1 and killed <= resumed[0] < EPISODES['ekf_dqn_p1'], launch_log[-3000:]


def test_ctrl_c_on_the_ray_driver_keeps_the_checkpoint(sweep, ray_head):
    tmp = sweep[0]
    spec = tmp / 'ray_interrupt.yaml'
    spec.write_text(SPEC.format(runs=tmp / 'ray_interrupt', results=tmp / 'ray_interrupt_r')
                    .replace('seeds: [7, 8],\n     episodes: 10', 'seeds: [9], episodes: 500'))
    folder = tmp / 'ray_interrupt' / 'ekf_dqn_p1_seed9'
    with open(tmp / 'ray_interrupt.log', 'w') as log:
        proc = sweep_process([str(spec), '--engine', 'ray', '--address', ray_head,
                              '--groups', 'ekf_dqn_p1', '--first-port', '11651'], log)
        deadline = time.monotonic() + 300
        while not checkpoints_held(folder) and proc.poll() is None \
                and time.monotonic() < deadline:
            time.sleep(0.1)
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=120)
    text = (tmp / 'ray_interrupt.log').read_text()
    assert code == 130, text[-3000:]
    assert 'interrupted: cancelling 1 runs' in text
    summary = json.loads((folder / 'summary.json').read_text())
    assert summary['status'] == 'interrupted' and 0 < summary['episodes'] < 500
    # The checkpoint of the interruption reached the driver: the rerun resumes from it.
    assert summary['episodes'] in checkpoints_held(folder)
