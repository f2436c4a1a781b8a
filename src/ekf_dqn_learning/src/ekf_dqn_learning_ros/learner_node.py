"""learner_node: trains or evaluates one algorithm over the lockstep ROS stack.

Thin: it reads parameters, builds the ROS-free Trainer around a LockstepEnv, publishes
one EpisodeSummary per episode on learner/episode and turns Ctrl-C / SIGTERM / a lost
simulator into a flushed CSV and a checkpoint on disk.
"""

import hashlib
import logging
import os
import sys

import rospy

from ekf_dqn_learning.actions import ActionSet
from ekf_dqn_learning.config import load_config
from ekf_dqn_learning.errors import LearnerError
from ekf_dqn_learning.reward import RewardFunction
from ekf_dqn_learning.trainer import Trainer
from ekf_dqn_learning.world_targets import load_target_centres
from ekf_dqn_msgs.msg import EpisodeSummary

from .lockstep_env import LockstepEnv, SimulatorLost

DEFAULT_DATUM = {'latitude': 0.0, 'longitude': 0.0, 'altitude': 0.0}


class LearnerNode:

    def __init__(self):
        self.config_path = rospy.get_param('~config')
        overrides = {'run': {}}
        for key, unset in (('seed', -1), ('episodes', 0), ('eval_episodes', -1)):
            value = rospy.get_param('~' + key, unset)
            if value != unset:
                overrides['run'][key] = value
        if rospy.has_param('~evaluate_after_training'):
            overrides['run']['evaluate_after_training'] = \
                rospy.get_param('~evaluate_after_training')
        self.config = load_config(self.config_path, overrides)
        # The GPS datum belongs to the world, not the learner: the launch file sets it once.
        datum = rospy.get_param('~datum', self.config['features']['gps_datum'])
        self.config['features']['gps_datum'] = {**DEFAULT_DATUM, **datum}
        # So is the drive: actions become twists here and wheel speeds again in the
        # simulator, with the same config/robot.yaml (the launch files load it as ~robot).
        robot = rospy.get_param('~robot', {})
        for key in ('wheel_radius', 'wheel_separation'):
            if key in robot:
                self.config['robot'][key] = float(robot[key])
        # And so are the targets: a state that uses them reads the world the simulator runs.
        world_file = rospy.get_param('~world_file', '')
        if world_file:
            self.config['features']['target_centres'] = [
                list(c) for c in load_target_centres(world_file)]
        self.mode = rospy.get_param('~mode', 'train')
        if self.mode not in ('train', 'evaluate'):
            raise LearnerError("~mode must be 'train' or 'evaluate', not %r" % self.mode)
        self.resume = rospy.get_param('~resume', False)
        self.overwrite = rospy.get_param('~overwrite', False)
        self.checkpoint = rospy.get_param('~checkpoint', '') or None
        self.env = LockstepEnv(
            ActionSet.from_config(self.config), self.config['features']['gps_datum'],
            RewardFunction.from_config(self.config),
            need_prediction=self.config['features']['source'] == 'ekf_prediction',
            need_sonar=self.config['features']['sonar'],
            randomize_start=rospy.get_param('~randomize_start',
                                            self.config['run']['randomize_start']),
            step_timeout=rospy.get_param('~step_timeout', 5.0),
            connect_timeout=rospy.get_param('~connect_timeout', 30.0),
            safety=rospy.get_param('~safety', False))
        self.episode_pub = rospy.Publisher('learner/episode', EpisodeSummary, queue_size=10,
                                           latch=True)
        runs_root = os.path.abspath(rospy.get_param('~runs_root', 'runs'))
        run_name = rospy.get_param('~run_name', '') or None
        self.trainer = Trainer(self.config, self.env, runs_root=runs_root, run_name=run_name,
                               on_episode=self.publish_episode, handle_signals=True,
                               environment=environment(world_file))

    def publish_episode(self, record, metrics):
        msg = EpisodeSummary(
            run_name=os.path.basename(self.trainer.run.path), algorithm=self.config['algorithm'],
            seed=self.config['run']['seed'], episode=record.episode, steps=record.steps,
            episode_return=record.episode_return, return_ma20=metrics.ma20(),
            success=record.success, targets_reached=record.targets_reached,
            collision=record.collision, hit_person=record.hit_person, timeout=record.timeout,
            epsilon=record.epsilon, mean_loss=record.mean_loss, mean_q=record.mean_q,
            sim_seconds=record.sim_s, wall_seconds=record.wall_s)
        msg.header.stamp = rospy.Time.now()
        self.episode_pub.publish(msg)

    def run(self):
        """Returns the process exit code: 0 done, 1 failed, 130 interrupted (resumable)."""
        if self.mode == 'evaluate':
            metrics = self.trainer.evaluate(checkpoint=self.checkpoint)
            report(self.trainer.run.path, 'greedy evaluation', metrics)
            return 0
        result = self.trainer.train(resume=self.resume, overwrite=self.overwrite)
        report(self.trainer.run.path, result.status, result.metrics)
        if not result.completed:
            return 130
        if self.config['run']['evaluate_after_training'] and self.config['run']['eval_episodes']:
            metrics = self.trainer.evaluate()
            report(self.trainer.run.path, 'greedy evaluation', metrics)
        return 0


# The task and sensor parameters that change what a run learns, read from the nodes that
# use them (the launch file loads config/tasks/<task>/ into them).
ENVIRONMENT_PARAMS = ('simulator/control_period', 'simulator/substeps', 'simulator/max_steps',
                      'simulator/gps/sigma_horizontal', 'simulator/gps/rate',
                      'ekf/prediction/period')


def environment(world_file):
    """What the run learns in besides its config, stored with the run (environment.json)."""
    env = {name: rospy.get_param(name, None) for name in ENVIRONMENT_PARAMS}
    if world_file:
        with open(world_file, 'rb') as stream:
            env['world_sha256'] = hashlib.sha256(stream.read()).hexdigest()
        env['world'] = os.path.basename(world_file)
    return env


def report(run_path, status, metrics):
    rospy.loginfo('run %s %s: %s', run_path, status,
                  ', '.join('%s=%s' % kv for kv in sorted(metrics.summary().items())))


def main():
    # Our own signal handling: Ctrl-C must reach the trainer as KeyboardInterrupt, so it
    # writes its checkpoint before the process ends.
    rospy.init_node('learner', disable_signals=True)
    # rospy sends Python logging to its log file only; the per-episode line is for people.
    progress = logging.StreamHandler(sys.stdout)
    progress.setFormatter(logging.Formatter('%(message)s'))
    core_log = logging.getLogger('ekf_dqn_learning')
    core_log.addHandler(progress)
    core_log.setLevel(logging.INFO)
    try:
        node = LearnerNode()
        code = node.run()
    except (LearnerError, SimulatorLost) as exc:
        rospy.logfatal('learner stopped: %s', exc)
        code = 1
    except KeyboardInterrupt:
        # Outside the training loop (start-up, evaluation): nothing to checkpoint.
        rospy.logwarn('learner interrupted')
        code = 130
    rospy.signal_shutdown('learner finished')
    return code
