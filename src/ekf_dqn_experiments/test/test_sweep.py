"""Experiment specs: parsing, run folders, what is left to do, progress."""

import json
import os

import pytest

from ekf_dqn_experiments.sweep import (DONE, TODO_EVALUATE, TODO_RESUME, TODO_TRAIN, Progress,
                                       format_duration, job_todo, load_spec)
from ekf_dqn_learning.errors import ConfigError

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))


def write_spec(tmp_path, text):
    path = tmp_path / 'spec.yaml'
    path.write_text(text)
    return str(path)


def test_shipped_specs_load_and_keep_study_and_report_seeds_apart():
    study = load_spec(os.path.join(REPO, 'config', 'experiments', 'study.yaml'), REPO)
    report = load_spec(os.path.join(REPO, 'config', 'experiments', 'reproduce.yaml'), REPO)
    study_seeds = {s for g in study.groups for s in g.seeds}
    report_seeds = {s for g in report.groups for s in g.seeds}
    assert report_seeds == {0, 1, 2, 3, 4}
    assert min(study_seeds) >= 100
    assert {g.name for g in report.groups} == {'qlearning', 'dqn', 'ekf_dqn_p0', 'ekf_dqn_p1',
                                               'ekf_dqn_p2'}
    assert len(report.jobs()) == 25 and len(report.jobs(['dqn'])) == 5
    paper = load_spec(os.path.join(REPO, 'config', 'experiments', 'reproduce_paper.yaml'), REPO)
    assert [g.name for g in paper.groups] == [g.name for g in report.groups][:3]
    assert all(g.algo.startswith('paper/') and g.task == 'paper' for g in paper.groups)
    assert paper.runs_root != report.runs_root and paper.results != report.results


def test_jobs_get_one_folder_per_group_and_seed(tmp_path):
    path = write_spec(tmp_path, 'runs_root: out\ngroups:\n'
                      '  - {name: a, algo: dqn, seeds: [3, 1]}\n'
                      '  - {name: b, algo: ekf_dqn_p1, task: paper, seeds: [2], episodes: 5}\n')
    spec = load_spec(path, REPO)
    names = [job.name for job in spec.jobs()]
    assert names == ['a_seed3', 'a_seed1', 'b_seed2']
    assert spec.jobs()[0].run_dir == os.path.join(REPO, 'out', 'a_seed3')
    assert spec.group('b').task == 'paper' and spec.group('b').episodes == 5
    assert spec.eval_episodes == 20


@pytest.mark.parametrize('text,match', [
    ('groups: []\n', 'groups'),
    ('groups:\n  - {name: a, algo: nope, seeds: [1]}\n', 'nope.yaml'),
    ('groups:\n  - {name: a, algo: dqn, task: fast, seeds: [1]}\n', 'tasks/fast'),
    ('groups:\n  - {name: a, algo: dqn, seeds: [1, 1]}\n', 'repeats'),
    ('groups:\n  - {name: a, algo: dqn, seeds: [-1]}\n', 'seeds'),
    ('groups:\n  - {name: a, algo: dqn}\n', 'seeds'),
    ('groups:\n  - {name: a, algo: dqn, seeds: [1], epochs: 3}\n', 'epochs'),
    ('groups:\n  - {name: a, algo: dqn, seeds: [1]}\n  - {name: a, algo: dqn, seeds: [2]}\n',
     'duplicate'),
    ('eval_episodes: -2\ngroups:\n  - {name: a, algo: dqn, seeds: [1]}\n', 'eval_episodes'),
    ('groups: [\n', 'malformed'),
])
def test_bad_specs_are_rejected_naming_the_problem(tmp_path, text, match):
    with pytest.raises(ConfigError, match=match):
        load_spec(write_spec(tmp_path, text), REPO)


def test_job_todo_reads_the_run_folder(tmp_path):
    spec = load_spec(write_spec(tmp_path, 'runs_root: %s\neval_episodes: 3\ngroups:\n'
                                '  - {name: a, algo: dqn, seeds: [1]}\n' % tmp_path), REPO)
    job = spec.jobs()[0]
    assert job_todo(job, 3) == TODO_TRAIN
    os.makedirs(os.path.join(job.run_dir, 'checkpoints'))
    assert job_todo(job, 3) == TODO_TRAIN          # a folder without a checkpoint restarts
    open(os.path.join(job.run_dir, 'checkpoints', 'checkpoint_000010.pt'), 'w').close()
    assert job_todo(job, 3) == TODO_RESUME
    summary = os.path.join(job.run_dir, 'summary.json')
    with open(summary, 'w') as stream:
        json.dump({'status': 'interrupted'}, stream)
    assert job_todo(job, 3) == TODO_RESUME
    with open(summary, 'w') as stream:
        json.dump({'status': 'completed'}, stream)
    assert job_todo(job, 3) == TODO_EVALUATE
    assert job_todo(job, 0) == DONE
    evaluation = os.path.join(job.run_dir, 'eval_summary.json')
    with open(evaluation, 'w') as stream:
        json.dump({'episodes': 2}, stream)
    assert job_todo(job, 3) == TODO_EVALUATE      # an evaluation of another length
    with open(evaluation, 'w') as stream:
        json.dump({'episodes': 3}, stream)
    assert job_todo(job, 3) == DONE
    with open(summary, 'w') as stream:
        stream.write('{"status": "compl')         # torn file: not finished
    assert job_todo(job, 3) == TODO_RESUME


def test_progress_eta_uses_finished_runs_and_workers():
    progress = Progress(total=10, already_done=2, workers=2)
    assert progress.line() == '2/10 runs done, ETA ?'
    progress.finished(60.0)
    progress.finished(120.0)
    # 6 runs left, 2 at a time, 90 s each.
    assert progress.eta_seconds() == pytest.approx(270.0)
    assert progress.line() == '4/10 runs done, ETA 4m30s'
    assert format_duration(3725) == '1h02m' and format_duration(42) == '42s'
