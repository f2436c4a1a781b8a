#!/usr/bin/env python3
"""Training through sim + EKF + learner in lockstep: a valid run folder, determinism,
and kill-and-resume giving the run an uninterrupted one gives."""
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
from ekf_dqn_learning.run_io import load_checkpoint, without_wall_clock

# catkin's devel-space relay runs this file from devel/lib: find the helpers beside it.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from learner_process import (finish, interrupt_after_rows, read_rows,  # noqa: E402
                             start_learner)

PKG = 'ekf_dqn_system_tests'
CONFIG = rospy.get_param('/learner_config', '')
RUN_TIMEOUT = 240.0
EPISODES = 3


class LearnerRuns(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix='learner_runs_')
        cls.config = CONFIG
        code, cls.straight_log = finish(start_learner('learner_a', CONFIG, cls.root, 'a'),
                                        RUN_TIMEOUT)
        cls.straight_code = code
        cls.straight = read_rows(os.path.join(cls.root, 'a', 'episodes.csv'))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def run_folder(self, name):
        return os.path.join(self.root, name)

    def test_1_straight_run_writes_a_valid_run_folder(self):
        self.assertEqual(self.straight_code, 0, self.straight_log[-3000:])
        self.assertEqual([int(r['episode']) for r in self.straight], list(range(EPISODES)))
        for row in self.straight:
            self.assertGreater(int(row['steps']), 0)
            ended = [row[k] == '1'
                     for k in ('success', 'collision', 'hit_person', 'timeout')]
            self.assertEqual(sum(ended), 1, row)
        folder = self.run_folder('a')
        for name in ('config.yaml', 'summary.json'):
            self.assertTrue(os.path.isfile(os.path.join(folder, name)), name)
        with open(os.path.join(folder, 'summary.json')) as stream:
            summary = json.load(stream)
        self.assertEqual(summary['status'], 'completed')
        checkpoints = sorted(os.listdir(os.path.join(folder, 'checkpoints')))
        self.assertIn('final.pt', checkpoints)
        self.assertIn('checkpoint_%06d.pt' % EPISODES, checkpoints)
        # The smoke config validates after episodes 2 and 3 (one greedy episode a round).
        rounds = read_rows(os.path.join(folder, 'validation.csv'))
        self.assertEqual([int(r['episodes_done']) for r in rounds], [2, 3])
        self.assertEqual(sum(int(r['selected']) for r in rounds), 1)
        self.assertIn('selected.pt', checkpoints)
        chosen = [int(r['episodes_done']) for r in rounds if r['selected'] == '1']
        self.assertEqual(summary['validation']['selected']['episodes_done'], chosen[0])
        selected = load_checkpoint(os.path.join(folder, 'checkpoints', 'selected.pt'))
        self.assertEqual(selected['episodes_done'], chosen[0])

    def test_2_same_seed_same_csv(self):
        code, log = finish(start_learner('learner_b', self.config, self.root, 'b'),
                           RUN_TIMEOUT)
        self.assertEqual(code, 0, log[-3000:])
        again = read_rows(os.path.join(self.run_folder('b'), 'episodes.csv'))
        self.assertEqual(without_wall_clock(again), without_wall_clock(self.straight))

    def test_3_kill_and_resume_matches_straight_run(self):
        csv_path = os.path.join(self.run_folder('c'), 'episodes.csv')
        proc = start_learner('learner_c', self.config, self.root, 'c')
        # At once after the first row: the learner has just started the second episode, so
        # the interrupt lands mid-episode however short the episodes are.
        self.assertTrue(interrupt_after_rows(proc, csv_path, 1, RUN_TIMEOUT, extra_wait=0.05),
                        'the run ended before it could be interrupted')
        code, log = finish(proc, 60.0)
        self.assertEqual(code, 130, log[-3000:])
        with open(os.path.join(self.run_folder('c'), 'summary.json')) as stream:
            self.assertEqual(json.load(stream)['status'], 'interrupted')
        self.assertLess(len(read_rows(csv_path)), EPISODES)
        code, log = finish(start_learner('learner_c2', self.config, self.root, 'c',
                                         resume=True), RUN_TIMEOUT)
        self.assertEqual(code, 0, log[-3000:])
        self.assertEqual(without_wall_clock(read_rows(csv_path)),
                         without_wall_clock(self.straight))

    def test_5_hard_kill_keeps_every_finished_episode(self):
        # SIGKILL: no handler runs, so only what was on disk after the last episode counts.
        csv_path = os.path.join(self.run_folder('d'), 'episodes.csv')
        proc = start_learner('learner_d', self.config, self.root, 'd')
        deadline = time.monotonic() + RUN_TIMEOUT
        while len(read_rows(csv_path)) < 1 and proc.poll() is None and \
                time.monotonic() < deadline:
            time.sleep(0.02)
        self.assertIsNone(proc.poll(), 'the run ended before it could be killed')
        proc.send_signal(signal.SIGKILL)
        finish(proc, 30.0)
        kept = read_rows(csv_path)
        self.assertGreaterEqual(len(kept), 1)
        self.assertFalse(os.path.exists(os.path.join(self.run_folder('d'), 'summary.json')))
        code, log = finish(start_learner('learner_d2', self.config, self.root, 'd',
                                         resume=True), RUN_TIMEOUT)
        self.assertEqual(code, 0, log[-3000:])
        self.assertIn('resumed', log)
        self.assertEqual(without_wall_clock(read_rows(csv_path)),
                         without_wall_clock(self.straight))

    def test_4_greedy_evaluation_of_the_selected_checkpoint(self):
        code, log = finish(start_learner('learner_eval', self.config, self.root, 'a',
                                         mode='evaluate'), RUN_TIMEOUT)
        self.assertEqual(code, 0, log[-3000:])
        rows = read_rows(os.path.join(self.run_folder('a'), 'eval_episodes.csv'))
        self.assertEqual(len(rows), 2)
        self.assertTrue(all(float(r['epsilon']) == 0.0 for r in rows), rows)
        with open(os.path.join(self.run_folder('a'), 'eval_summary.json')) as stream:
            summary = json.load(stream)
        self.assertEqual(summary['episodes'], 2)
        # The run's policy: the network of its best validation round.
        self.assertEqual(summary['policy']['checkpoint'], 'selected.pt')
        # Evaluation must not touch the training record.
        self.assertEqual(read_rows(os.path.join(self.run_folder('a'), 'episodes.csv')),
                         self.straight)


if __name__ == '__main__':
    rospy.init_node('test_learner_runs')
    rostest.rosrun(PKG, 'learner_runs', LearnerRuns)
