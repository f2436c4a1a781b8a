"""catkin_make install gives a working stack: an installed workspace (launch files, configs,
worlds, models and nodes all from catkin_ws/install) trains one episode through
`roslaunch ekf_dqn_bringup navigation.launch`.

Run by scripts/run_tests.sh (pytest, needs the built workspace, no roscore).
"""

import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WS = os.path.join(ROOT, 'catkin_ws')
INSTALL = os.path.join(WS, 'install')
PORT = 11795


def in_install(command, timeout):
    """`command` in a shell that sourced only the install space's setup."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(('ROS_', 'CMAKE_PREFIX_PATH', 'PYTHONPATH', 'LD_LIBRARY_PATH',
                                'PKG_CONFIG_PATH'))}
    env['ROS_MASTER_URI'] = 'http://localhost:%d' % PORT
    env['PATH'] = '/usr/bin:' + env.get('PATH', '')
    return subprocess.run(['bash', '-c', 'source %s/setup.bash && %s' % (INSTALL, command)],
                          cwd='/', env=env, capture_output=True, text=True, timeout=timeout)


def test_an_installed_workspace_runs_one_episode(tmp_path):
    # catkin_make takes the workspace from $PWD, not from the working directory.
    built = subprocess.run(['catkin_make', 'install', '-j1'], cwd=WS, env=dict(os.environ, PWD=WS),
                           capture_output=True, text=True, timeout=900)
    assert built.returncode == 0, built.stdout[-3000:] + built.stderr[-3000:]
    found = in_install('for p in ekf_dqn_bringup ekf_dqn_sim ekf_dqn_estimation '
                       'ekf_dqn_learning ekf_dqn_safety; do rospack find $p; done', 60)
    assert found.returncode == 0, found.stderr
    for path in found.stdout.split():
        assert path.startswith(INSTALL + '/'), found.stdout
    # The share folder holds real copies, not links back into the repository.
    share = os.path.join(INSTALL, 'share', 'ekf_dqn_bringup')
    for sub in ('launch/navigation.launch', 'config/worlds/track.yaml', 'config/robot.yaml'):
        assert os.path.isfile(os.path.join(share, sub)) and \
            not os.path.islink(os.path.join(share, sub.split('/')[0])), sub
    run = in_install('roslaunch -p %d ekf_dqn_bringup navigation.launch algo:=dqn episodes:=1 '
                     'evaluate:=false run_name:=installed runs_root:=%s' % (PORT, tmp_path), 600)
    log = run.stdout[-4000:] + run.stderr[-4000:]
    folder = tmp_path / 'installed'
    summary = json.loads((folder / 'summary.json').read_text())
    assert summary['status'] == 'completed' and summary['episodes'] == 1, log
    rows = (folder / 'episodes.csv').read_text().splitlines()
    assert len(rows) == 2, log  # header + one episode
