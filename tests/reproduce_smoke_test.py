"""make reproduce in small, through the real stack: 2 algorithms x 2 seeds x 3 episodes and
EKF-DQN(0) (the filtered state, ekf/odom) x 1 seed, 2 ROS graphs at a time, then the report;
a second invocation runs nothing again.

Run by scripts/run_tests.sh (pytest, needs the built workspace sourced, no roscore).
"""

import json
import os
import subprocess
import sys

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
     episodes: 3}}
  - {{name: ekf_dqn_p0, label: EKF-DQN(0), algo: ekf_dqn_p0, task: default, seeds: [7],
     episodes: 3}}
"""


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
        assert summary['status'] == 'completed' and summary['episodes'] == 3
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
