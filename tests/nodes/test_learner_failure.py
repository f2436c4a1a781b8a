#!/usr/bin/env python3
"""The learner stops with an error, within seconds, when the EKF or the simulator dies under
it: exit code 1, a message naming what it was waiting for, summary.json status 'failed' and
a checkpoint it can resume from. Simulator, EKF and learner are children of this client
(a node rostest launched that dies would itself fail the test)."""
import json
import os
import shutil
import signal
import sys
import tempfile
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from learner_process import finish, read_rows, start_learner  # noqa: E402
import stack_process  # noqa: E402

from ekf_dqn_learning.run_io import load_checkpoint  # noqa: E402

PKG = 'ekf_dqn_system_tests'
STEP_TIMEOUT = 3.0     # s, the learner's ~step_timeout
EXIT_WITHIN = 15.0     # s of wall time from the kill to the learner's exit
START_TIMEOUT = 60.0   # s for the first episode to finish (failure guard only)
RUN = 'run'


class LearnerFailure(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='learner_failure_')
        self.config_dir = rospy.get_param('/system_tests/config_dir')
        self.config = rospy.get_param('/system_tests/learner_config')
        world = rospy.get_param('/system_tests/world_file')
        self.procs = {}
        self.procs['simulator'] = stack_process.start_simulator(
            'simulator', self.config_dir, world, self.log('simulator'))
        self.procs['ekf'] = stack_process.start_ekf('ekf', self.config_dir, self.log('ekf'))
        self.learner = self.start('learner_fail')
        self.csv = os.path.join(self.tmp, RUN, 'episodes.csv')

    def tearDown(self):
        if self.learner.poll() is None:
            self.learner.kill()
            self.learner.communicate()
        for proc in self.procs.values():
            stack_process.stop(proc)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def log(self, name):
        return os.path.join(self.tmp, name + '.log')

    def start(self, name, resume=False):
        # The GPS datum, as navigation.launch gives it to the learner.
        stack_process.load_private_params(name, self.config_dir, ('datum.yaml',))
        return start_learner(name, self.config, self.tmp, RUN, resume=resume,
                             step_timeout=STEP_TIMEOUT)

    def wait_for_rows(self, proc, rows):
        deadline = time.monotonic() + START_TIMEOUT
        while time.monotonic() < deadline and proc.poll() is None:
            if len(read_rows(self.csv)) >= rows:
                return
            time.sleep(0.05)
        code, out = finish(proc, 5.0) if proc.poll() is not None else (None, '')
        self.fail('no %d episode rows in %.0f s (learner exit %s):\n%s\nekf:\n%s\nsim:\n%s'
                  % (rows, START_TIMEOUT, code, out[-3000:],
                     stack_process.read_log(self.procs['ekf'])[-1500:],
                     stack_process.read_log(self.procs['simulator'])[-1500:]))

    def kill_and_check(self, victim, waited_for):
        """kill -9 `victim` mid-episode; returns the learner's output."""
        self.wait_for_rows(self.learner, 1)
        time.sleep(0.3)  # into the next episode
        self.assertIsNone(self.learner.poll(), 'the learner ended before the kill')
        os.kill(self.procs[victim].pid, signal.SIGKILL)
        killed = time.monotonic()
        code, out = finish(self.learner, EXIT_WITHIN + 5.0)
        elapsed = time.monotonic() - killed
        stopped = [line for line in out.splitlines() if 'learner stopped' in line]
        rospy.loginfo('learner_failure: %s killed -> learner exit %s after %.2f s wall: %s',
                      victim, code, elapsed, stopped[-1] if stopped else '(no message)')
        self.assertEqual(code, 1, out[-3000:])
        self.assertLess(elapsed, EXIT_WITHIN)
        self.assertTrue(any(w in out for w in waited_for),
                        'output names none of %s:\n%s' % (waited_for, out[-3000:]))
        folder = os.path.join(self.tmp, RUN)
        with open(os.path.join(folder, 'summary.json')) as stream:
            self.assertEqual(json.load(stream)['status'], 'failed')
        checkpoints = sorted(f for f in os.listdir(os.path.join(folder, 'checkpoints'))
                             if f.startswith('checkpoint_'))
        self.assertTrue(checkpoints, 'no checkpoint after the failure')
        payload = load_checkpoint(os.path.join(folder, 'checkpoints', checkpoints[-1]))
        rows = len(read_rows(self.csv))
        self.assertGreaterEqual(payload['episodes_done'], 1)
        # A failure between an episode's CSV row and its snapshot leaves one row more.
        self.assertIn(rows - payload['episodes_done'], (0, 1))
        self.assertEqual(checkpoints[-1], 'checkpoint_%06d.pt' % payload['episodes_done'])
        self.episodes_done = payload['episodes_done']
        return out

    def test_a_ekf_dies(self):
        out = self.kill_and_check('ekf', ['waiting for ekf/prediction'])
        # It says what it knows: the EKF is gone, the simulator is not.
        self.assertIn('ekf_node gone', out)
        self.assertIn('simulator_node (/simulator) is alive', out)
        self.assertNotIn('die?', out)
        # Resumable: with a fresh EKF the run continues from the checkpoint's episode.
        self.procs['ekf'] = stack_process.start_ekf('ekf', self.config_dir, self.log('ekf2'))
        self.learner = self.start('learner_resume', resume=True)
        self.wait_for_rows(self.learner, self.episodes_done + 2)
        self.learner.send_signal(signal.SIGINT)
        code, out = finish(self.learner, 30.0)
        self.assertEqual(code, 130, out[-3000:])
        # The stop trims a row that its checkpoint does not hold yet, so at least one of
        # the two new rows stays, and the CSV numbers its episodes without gap or repeat.
        episodes = [int(r['episode']) for r in read_rows(self.csv)]
        self.assertEqual(episodes, list(range(len(episodes))))
        self.assertGreaterEqual(len(episodes), self.episodes_done + 1)

    def test_b_simulator_dies(self):
        out = self.kill_and_check('simulator', ['waiting for mission/status', 'sim/reset'])
        # Mid-episode the tick times out (then the simulator is named as gone); during a
        # reset the service call fails first.
        self.assertTrue('simulator_node gone' in out or 'sim/reset' in out, out[-3000:])
        self.assertNotIn('alive but slow', out)


if __name__ == '__main__':
    rospy.init_node('test_learner_failure')
    rostest.rosrun(PKG, 'learner_failure', LearnerFailure)
