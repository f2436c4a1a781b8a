"""learner_node: trains or evaluates one algorithm over the lockstep ROS stack.

Thin: it reads parameters, builds the ROS-free Trainer around a LockstepEnv, publishes
one EpisodeSummary per episode on learner/episode and turns Ctrl-C / SIGTERM / a lost
simulator into a flushed CSV and a checkpoint on disk.
"""

import hashlib
import logging
import os
import signal
import sys

import rospy

from ekf_dqn_learning import node_params
from ekf_dqn_learning.actions import ActionSet
from ekf_dqn_learning.config import load_config, resolve
from ekf_dqn_learning.errors import LearnerError
from ekf_dqn_learning.node_params import UNSET
from ekf_dqn_learning.reward import RewardFunction
from ekf_dqn_learning.world_targets import (apply_world_targets, load_target_centres,
                                            training_worlds)
from ekf_dqn_msgs.msg import EpisodeSummary

from .lockstep_env import LockstepEnv, SimulatorLost

# The EKF node's horizon P (config/ekf.yaml prediction/horizon), relative to the learner.
EKF_HORIZON_PARAM = 'ekf/prediction/horizon'


def private_param(name):
    return rospy.get_param('~' + name)


def private_param_names():
    """The parameters set in this node's private namespace, relative ('robot/mass')."""
    prefix = rospy.get_name().rstrip('/') + '/'
    return [name[len(prefix):] for name in rospy.get_param_names() if name.startswith(prefix)]


class LearnerNode:

    def __init__(self):
        params = node_params.read_params(private_param, private_param_names())
        self.mode = params['mode']
        self.params = params
        overrides = {'run': {}}
        for key, unset in (('seed', -1), ('episodes', 0), ('eval_episodes', -1)):
            if params[key] != unset:
                overrides['run'][key] = params[key]
        if params['evaluate_after_training'] is not UNSET:
            overrides['run']['evaluate_after_training'] = params['evaluate_after_training']
        self.policy = None
        if self.mode == 'demo':
            # The policy drives with the config it was trained with (its file holds it);
            # only the seed of the demo's episodes and the facts of the world change below.
            self.config_path = params['policy']
            # Here, not at the top: policy and trainer import torch (over a second of CPU),
            # which waits until a bad parameter or config could have been refused.
            from ekf_dqn_learning.policy import read_policy
            self.policy = read_policy(self.config_path)
            self.config = resolve(self.policy.config, source=self.config_path)
            if params['seed'] != -1:
                self.config['run']['seed'] = params['seed']
        else:
            self.config_path = params['config']
            self.config = load_config(self.config_path, overrides)
        # The GPS datum belongs to the world, not the learner: the launch file sets it once.
        if params['datum'] is not UNSET:
            self.config['features']['gps_datum'] = params['datum']
        # So is the drive: actions become twists here and wheel speeds again in the
        # simulator, with the same config/robot.yaml (the launch files load it as ~robot).
        robot = params['robot'] if params['robot'] is not UNSET else {}
        for key in ('wheel_radius', 'wheel_separation'):
            if key in robot:
                self.config['robot'][key] = robot[key]
        if 'max_wheel_speed' in robot:
            node_params.check_actions(self.config, self.config_path, robot['max_wheel_speed'])
        self.check_ekf_horizon()
        # And so are the targets: a state that uses them reads the world the simulator runs,
        # and the next-target one-hot has one slot per target of that world (plus "all
        # reached").
        world_file = params['world_file']
        if world_file:
            apply_world_targets(self.config, load_target_centres(world_file))
        worlds = training_worlds(self.config, world_file, self.config_path,
                                 worlds_dir=params['worlds_dir'])
        # Only now torch (through the trainer): every input above is checked without it.
        from ekf_dqn_learning.trainer import Trainer
        self.resume = params['resume']
        self.overwrite = params['overwrite']
        self.checkpoint = params['checkpoint'] or None
        randomize_start = params['randomize_start']
        if randomize_start is UNSET:
            randomize_start = self.config['run']['randomize_start']
        self.env = LockstepEnv(
            ActionSet.from_config(self.config), self.config['features']['gps_datum'],
            RewardFunction.from_config(self.config),
            ekf_topic=node_params.ekf_state_topic(self.config),
            need_sonar=self.config['features']['sonar'],
            randomize_start=randomize_start, step_timeout=params['step_timeout'],
            connect_timeout=params['connect_timeout'], safety=params['safety'],
            synchronous_commands=self.mode != 'demo')
        self.episode_pub = rospy.Publisher('learner/episode', EpisodeSummary, queue_size=10,
                                           latch=True)
        runs_root = os.path.abspath(params['runs_root'])
        run_name = params['run_name'] or None
        self.trainer = Trainer(self.config, self.env, runs_root=runs_root, run_name=run_name,
                               on_episode=self.publish_episode, handle_signals=True,
                               environment=environment(world_file, worlds), worlds=worlds)

    def check_ekf_horizon(self):
        """EKF-DQN(p) needs p <= the EKF's horizon: read the EKF's own parameter (the EKF
        node `ekf` beside the learner), so a too-long horizon stops the run before its
        first episode. Without that parameter the first tick's prediction is checked."""
        if self.config['features']['source'] != 'ekf_prediction':
            return
        name = rospy.resolve_name(EKF_HORIZON_PARAM)
        if not rospy.has_param(name):
            rospy.logwarn('no parameter %s: features.prediction_horizon is checked against '
                          'the first EKF prediction instead', name)
            return
        node_params.check_prediction_horizon(self.config, self.config_path,
                                             rospy.get_param(name), name)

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
        """Returns the process exit code: 0 done, 1 failed, 130 interrupted (resumable;
        a demo stopped by Ctrl-C / SIGTERM is not resumed, but its folder is complete)."""
        if self.mode == 'demo':
            agent = self.policy.build_agent(self.config, self.trainer.features)
            rospy.loginfo('demo: %s policy %s (%s), state %s, greedy: no exploration, no '
                          'learning', self.config['algorithm'], self.config_path,
                          self.policy.kind, list(self.trainer.features.names))
            result = self.trainer.drive(agent, duration=self.params['duration'],
                                        episodes=self.params['episodes'],
                                        policy_path=os.path.abspath(self.config_path))
            report(self.trainer.run.path, 'demo %s' % result.status, result.metrics)
            return 0 if result.completed else 130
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


def _sha256(path):
    with open(path, 'rb') as stream:
        return hashlib.sha256(stream.read()).hexdigest()


def environment(world_file, worlds=None):
    """What the run learns in besides its config, stored with the run (environment.json)."""
    env = {name: rospy.get_param(name, None) for name in ENVIRONMENT_PARAMS}
    if world_file:
        env['world_sha256'] = _sha256(world_file)
        env['world'] = os.path.basename(world_file)
    for what in ('training', 'validation'):
        if worlds and worlds.get(what):
            env['%s_worlds_sha256' % what] = [_sha256(path) for path, _ in worlds[what]]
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
        # Started: from here on Ctrl-C is a KeyboardInterrupt (nodes/learner_node ends the
        # process quietly until now), which training turns into a checkpoint.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        code = node.run()
    except (LearnerError, SimulatorLost) as exc:
        rospy.logfatal('learner stopped: %s', exc)
        code = 1
    except KeyboardInterrupt:
        # Outside the training loop (evaluation): nothing to checkpoint.
        rospy.logwarn('learner interrupted')
        code = 130
    rospy.signal_shutdown('learner finished')
    return code
