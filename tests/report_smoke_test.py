"""`make run RECORD=1` then `make report` through the real stack: the bag the launch file
records is the one the report reads (topic names, types, episode links), and the report's
numbers are the run's episodes.csv's.

Run by scripts/run_tests.sh (pytest, needs the built workspace; run.sh starts its own
master on a free port).
"""

import csv
import json
import subprocess

from script_process import ROOT, script_env

TIMEOUT = 600.0


def test_make_report_reads_what_make_run_records(tmp_path):
    env = script_env(tmp_path)
    recording = dict(env, EPISODES='3', RECORD='1', RUN='recorded')
    run = subprocess.run(['scripts/run.sh'], cwd=ROOT, env=recording,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         timeout=TIMEOUT)
    assert run.returncode == 0, run.stdout[-3000:]
    folder = tmp_path / 'runs' / 'recorded'
    assert (folder / 'run.bag').is_file()
    made = subprocess.run(['make', '--no-print-directory', 'report', 'RUN=recorded'], cwd=ROOT,
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=TIMEOUT)
    assert made.returncode == 0, made.stderr[-3000:]
    with open(folder / 'episodes.csv', newline='') as stream:
        rows = list(csv.DictReader(stream))
    with open(folder / 'report' / 'report.json') as stream:
        report = json.load(stream)
    # Every topic the report uses was recorded, but the safety node's (no safety node here).
    assert [n for n in report['notes'] if 'not in the bag' in n] == []
    assert any('no safety node' in n for n in report['notes'])
    drawn = [e['episode'] for e in report['episodes']]
    assert drawn[0] == 0 and drawn[-1] == len(rows) - 1
    for episode in report['episodes']:
        facts = dict(episode['facts'])
        row = rows[episode['episode']]
        assert facts['steps'] == int(row['steps'])
        assert facts['return'] == '%.3f' % float(row['return'])
        assert episode['ekf']['ticks'] == int(row['steps']) + 1  # ticks 0..steps
        for name, _ in episode['figures']:
            assert (folder / 'report' / name).is_file()
    assert 'runs/recorded/report/index.html' in made.stdout or 'report/index.html' in made.stdout
