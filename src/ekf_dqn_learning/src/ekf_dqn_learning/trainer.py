"""ROS-free training and greedy evaluation loop over an Env.

One episode: reset(seed) -> features -> epsilon-greedy act -> step -> store (s, a, r, s',
done) -> learn, until done. Episode rows go to episodes.csv as they finish; checkpoints are
taken at episode boundaries only, so a resumed run replays the interrupted episode from its
start with the same seed and reproduces an uninterrupted run exactly.
"""

import copy
import logging
import os
import signal
import threading
import time

from .actions import ActionSet
from .agents import Transition, make_agent
from .errors import CheckpointError, ConfigError, LearnerError
from .features import FeatureExtractor
from .metrics import EpisodeRecord, RunMetrics, WallTimeSplit, json_safe
from .run_io import (ENVIRONMENT_FILE, VALIDATION_FILE, RunDirectory, load_checkpoint,
                     read_json_file, records_from_checkpoint, save_checkpoint,
                     write_trajectory_csv)
from .seeding import (capture_global_rng, episode_seed, episode_world, restore_global_rng,
                      seed_everything)
from .validation import (ValidationRound, ValidationSchedule, selected_round, validation_seed,
                         write_validation_csv)

LOG = logging.getLogger(__name__)

TRAIN_SEED_STREAM = 0
EVAL_SEED_STREAM = 1

# Keys a resumed run may change: they decide how long and how it reports, not what it learns.
_RESUMABLE_KEYS = ('episodes', 'checkpoint_every', 'keep_checkpoint_every', 'eval_episodes',
                   'plot', 'evaluate_after_training')
# Config sections added after checkpoints were first written that do not change what a run
# learns: a checkpoint without one takes the current config's (an older run resumed today
# validates from then on), so it still resumes and evaluates.
_SECTIONS_ADDED_LATER = ('validation',)
# Keys added to a section later, with the value every run before them had: a checkpoint
# without one was made with that value (dqn.n_step: one-step returns).
_KEYS_ADDED_LATER = {('dqn', 'n_step'): 1}


class _StopRequested(Exception):
    pass


class TrainResult:

    def __init__(self, status, metrics, checkpoint):
        self.status = status            # 'completed' or 'interrupted'
        self.metrics = metrics
        self.checkpoint = checkpoint    # path of the last checkpoint written

    @property
    def completed(self):
        return self.status == 'completed'


class Trainer:
    """Owns the agent, the features and the run folder for one run.

    `on_episode(record, metrics)` is called after every finished episode (the ROS node
    publishes EpisodeSummary there). `handle_signals` installs a SIGTERM handler that stops
    at the next tick, when called from the main thread.
    """

    def __init__(self, config, env, runs_root='runs', run_name=None, on_episode=None,
                 handle_signals=True, environment=None, worlds=None):
        self.config = config
        self.env = env
        # run.training_worlds and validation.worlds: {'home': (file, target centres),
        # 'training': [(file, centres)], 'validation': [(file, centres)]}; None: every
        # episode in the simulator's world, as it was started.
        self.worlds = worlds
        # What the run learns in besides its config (the task: control tick, episode
        # length, sensor noise, world); a resume in another environment is refused.
        self.environment = environment
        self.run = RunDirectory(runs_root, run_name or config['run']['name'])
        self.features = FeatureExtractor.from_config(config)
        self.actions = ActionSet.from_config(config)
        self.on_episode = on_episode
        self.handle_signals = handle_signals
        self.agent = None
        self.metrics = RunMetrics()
        self.validation = ValidationSchedule.from_config(config)
        self.validation_rounds = []
        # Wall time of this process's rounds (a diagnostic, like wall_split).
        self.validation_wall_s = 0.0
        # Where this process's wall time per step went (not checkpointed: a diagnostic).
        self.wall_split = WallTimeSplit()
        self._stop_requested = False
        # What evaluate() drove, for eval_summary.json.
        self._evaluated = {}

    def request_stop(self):
        """Ask the loop to stop at the next tick (thread- and signal-handler-safe)."""
        self._stop_requested = True

    # ----------------------------------------------------------------- training

    def train(self, resume=False, overwrite=False):
        """Train run.episodes episodes (continuing the latest checkpoint when resume)."""
        self._stop_requested = False
        if resume:
            start = self._resume()
        else:
            start = self._start_fresh(overwrite)
        total = self.config['run']['episodes']
        every = self.config['run']['checkpoint_every']
        snapshot = self._snapshot()
        last_checkpoint = None
        interrupted = False
        previous_handler = self._install_sigterm_handler()
        try:
            for episode in range(start, total):
                record = self._run_episode(episode, learn=True)
                self.metrics.add(record)
                selected = self.validation.due(len(self.metrics), total) and self._validate()
                snapshot = self._snapshot()
                if selected:
                    # Before the periodic checkpoint: a resume from that checkpoint never
                    # finds an older network under selected.pt than its rounds name.
                    save_checkpoint(self.run.selected_checkpoint_path(), snapshot)
                # Checkpoint before the CSV row: a row on disk is always in a checkpoint
                # too (with checkpoint_every 1), so a hard kill never strands one.
                if len(self.metrics) % every == 0 or len(self.metrics) == total:
                    last_checkpoint = self._write_checkpoint(snapshot)
                self._finish_episode(record)
        except (KeyboardInterrupt, _StopRequested):
            interrupted = True
        except Exception:
            # The environment died (or anything else broke): keep what was learnt so far
            # resumable before the error goes up.
            self._stop_early(snapshot, 'failed')
            raise
        finally:
            self._restore_sigterm_handler(previous_handler)
        if interrupted:
            last_checkpoint = self._stop_early(snapshot, 'interrupted')
            return TrainResult('interrupted', self.metrics, last_checkpoint)
        if last_checkpoint != self.run.checkpoint_path(snapshot['episodes_done']):
            last_checkpoint = self._write_checkpoint(snapshot)
        save_checkpoint(self.run.final_checkpoint_path(), snapshot)
        self._write_summary('completed')
        self._plot()
        return TrainResult('completed', self.metrics, last_checkpoint)

    def _stop_early(self, snapshot, status):
        """Checkpoint of the last finished episode, for a run that stops before its end."""
        self.agent.abort_episode()
        # A stop between an episode's end and its snapshot leaves one record more than the
        # snapshot; resume replays that episode, so report the snapshot.
        self.metrics = RunMetrics(self.metrics.records[:snapshot['episodes_done']])
        self._restore_validation(snapshot)
        self._repair_selected(snapshot)
        # The CSV may lack the snapshot's last row, or hold a row torn by the interrupt.
        self.run.episodes.rewrite(self.metrics.records)
        checkpoint = self._write_checkpoint(snapshot)
        LOG.warning('%s after %d episodes; checkpoint %s (resume continues from episode %d)',
                    status, len(self.metrics), checkpoint, len(self.metrics))
        self._write_summary(status)
        return checkpoint

    def _start_fresh(self, overwrite):
        held = self._held_episodes()
        if held and not overwrite:
            raise LearnerError('%s already holds a run (%s); resume it, or start it afresh '
                               'with overwrite (navigation.launch overwrite:=true, make run '
                               'OVERWRITE=1), or pick another run name' % (self.run.path, held))
        if held:
            LOG.warning('overwriting %s (%s)', self.run.path, held)
        # Nothing of an earlier run may survive a fresh start: an old checkpoint would be
        # resumed later as if it were this run's.
        self.run.clear_outputs()
        self.run.create()
        self.run.write_config(self.config)
        if self.environment is not None:
            self.run.write_json(ENVIRONMENT_FILE, self.environment)
        self._build_agent()
        self.metrics = RunMetrics()
        self.validation_rounds = []
        self.run.episodes.rewrite([])
        LOG.info('run %s: %s, %d features %s, %d actions, seed %d', self.run.path,
                 self.config['algorithm'], self.features.dim, list(self.features.names),
                 len(self.actions), self.config['run']['seed'])
        return 0

    def _held_episodes(self):
        """What a fresh start would destroy, in words ('' when nothing)."""
        latest = self.run.latest_checkpoint()
        rows = self.run.episode_rows()
        parts = []
        if rows:
            parts.append('%d finished episodes in episodes.csv' % rows)
        if latest is not None:
            parts.append('checkpoint %s' % os.path.basename(latest))
        elif os.path.isfile(self.run.final_checkpoint_path()):
            parts.append('a final checkpoint')
        return ', '.join(parts)

    def _resume(self):
        path = self.run.latest_checkpoint()
        if path is None:
            raise CheckpointError(self.run.checkpoint_dir, 'no checkpoint to resume from')
        payload = load_checkpoint(path)
        self._check_feature_layout(payload, path)
        self._check_resumable_config(payload['config'], path)
        self._check_environment()
        self._build_agent()
        try:
            self.agent.load_state_dict(payload['agent'])
        except (KeyError, ValueError, RuntimeError) as exc:
            raise CheckpointError(path, 'does not fit this config: %s' % exc) from None
        records = records_from_checkpoint(payload)
        if len(records) != payload['episodes_done']:
            raise CheckpointError(path, 'holds %d episode records for %d episodes'
                                  % (len(records), payload['episodes_done']))
        self.metrics = RunMetrics(records)
        self._restore_validation(payload)
        self._repair_selected(payload)
        # The CSV may have rows past the checkpoint (episodes that will be replayed).
        self.run.episodes.rewrite(records)
        self.run.write_config(self.config)
        LOG.info('resumed %s at episode %d from %s', self.run.path, len(records), path)
        return len(records)

    def _check_environment(self):
        if self.environment is None:
            return
        stored = read_json_file(self.run.file(ENVIRONMENT_FILE))
        current = json_safe(self.environment)
        if stored is None or stored == current:
            return
        changed = sorted(k for k in set(stored) | set(current) if stored.get(k) != current.get(k))
        raise ConfigError(self.run.file(ENVIRONMENT_FILE), 'the run was trained in another '
                          'environment (%s differ: %s now, %s then), so it cannot be continued '
                          'here' % (', '.join(changed), {k: current.get(k) for k in changed},
                                    {k: stored.get(k) for k in changed}))

    def _check_feature_layout(self, payload, path):
        """A network only fits the state layout it was trained on; the one-hot of the next
        target is sized by the world's number of targets, so say that when it is the cause."""
        stored = payload.get('feature_names')
        current = list(self.features.names)
        if stored is None or list(stored) == current:
            return
        stored_targets = sum(1 for n in stored if n.startswith('target_') and n[7:].isdigit())
        current_targets = sum(1 for n in current if n.startswith('target_') and n[7:].isdigit())
        if stored_targets and current_targets and stored_targets != current_targets:
            raise CheckpointError(path, 'was trained on a world with %d targets (a %d-slot '
                                  'next-target one-hot), this world has %d '
                                  '(features.num_targets %d): its network cannot drive here'
                                  % (stored_targets - 1, stored_targets, current_targets - 1,
                                     current_targets - 1))
        raise CheckpointError(path, 'was trained on the state %s, this config builds %s'
                              % (list(stored), current))

    def _check_resumable_config(self, stored, path):
        current = copy.deepcopy(self.config)
        stored = copy.deepcopy(stored)
        for section in _SECTIONS_ADDED_LATER:
            stored.setdefault(section, current[section])
        for (section, key), value in _KEYS_ADDED_LATER.items():
            if isinstance(stored.get(section), dict):
                stored[section].setdefault(key, value)
        for key in _RESUMABLE_KEYS:
            current['run'].pop(key, None)
            stored['run'].pop(key, None)
        for section in sorted(set(current) | set(stored)):
            if current.get(section) != stored.get(section):
                raise ConfigError(self.run.config_path, 'differs from the checkpoint %s, so the '
                                  'run cannot be resumed with it' % path, key=section)

    def _build_agent(self):
        seed = self.config['run']['seed']
        seed_everything(seed)
        self.agent = make_agent(self.config, self.features, seed)

    def _snapshot(self):
        """Everything needed to continue exactly from this episode boundary, deep-copied."""
        return copy.deepcopy({
            'episodes_done': len(self.metrics),
            'algorithm': self.config['algorithm'],
            'config': self.config,
            'feature_names': list(self.features.names),
            'agent': self.agent.state_dict(),
            'records': [record.to_dict() for record in self.metrics.records],
            'validation': [r.to_dict() for r in self.validation_rounds],
        })

    # --------------------------------------------------------------- validation

    def _validate(self):
        """One greedy validation round of the network as it is now; True when it is the best
        round so far (its network becomes selected.pt)."""
        # Greedy acting may still draw (Q-learning breaks ties at random), and so may code
        # anywhere under it: put every stream back, so training continues as if the round had
        # not happened.
        agent_rng = self.agent.rng.bit_generator.state
        global_rng = capture_global_rng()
        run_seed = self.config['run']['seed']
        started = time.perf_counter()
        records = [self._run_episode(i, learn=False, seed=validation_seed(run_seed, i),
                                     world=self._validation_world(i))
                   for i in range(self.validation.episodes)]
        self.validation_wall_s += time.perf_counter() - started
        self.agent.rng.bit_generator.state = agent_rng
        restore_global_rng(global_rng)
        result = ValidationRound.from_records(len(self.metrics), records)
        self.validation_rounds.append(result)
        write_validation_csv(self.run.file(VALIDATION_FILE), self.validation_rounds)
        best = selected_round(self.validation_rounds)
        LOG.info('validation after %d episodes: %d/%d successes, return %.3f; selected: '
                 'episode %d', result.episodes_done, result.successes, result.episodes,
                 result.mean_return, best.episodes_done)
        return best is result

    def _restore_validation(self, snapshot):
        self.validation_rounds = [ValidationRound(**r) for r in snapshot.get('validation', [])]
        if self.validation.enabled:
            write_validation_csv(self.run.file(VALIDATION_FILE), self.validation_rounds)

    def _repair_selected(self, snapshot):
        """selected.pt for a snapshot whose own round is the best: a stop between taking the
        snapshot and the end of writing selected.pt would otherwise leave the previous best
        there, and no later round rewrites it."""
        best = selected_round(self.validation_rounds)
        if best is None or best.episodes_done != snapshot['episodes_done']:
            return
        path = self.run.selected_checkpoint_path()
        try:
            current = load_checkpoint(path)['episodes_done']
        except CheckpointError:
            current = None
        if current != snapshot['episodes_done']:
            save_checkpoint(path, snapshot)

    def _write_checkpoint(self, snapshot):
        path = self.run.checkpoint_path(snapshot['episodes_done'])
        save_checkpoint(path, snapshot)
        # Only after the new file is complete: a kill in between leaves both, never none.
        self.run.prune_checkpoints(snapshot['episodes_done'],
                                   self.config['run']['keep_checkpoint_every'])
        return path

    def _finish_episode(self, record):
        self.run.episodes.append(record)
        successes = sum(r.success for r in self.metrics.records)
        LOG.info('episode %d/%d return %.3f ma20 %.3f success %d/%d (%.1f%%) eps %.3f '
                 'loss %.4g steps %d %.0f steps/s', record.episode + 1,
                 self.config['run']['episodes'], record.episode_return, self.metrics.ma20(),
                 successes, len(self.metrics), 100.0 * self.metrics.success_rate(),
                 record.epsilon, record.mean_loss, record.steps, record.steps_per_s)
        if self.on_episode is not None:
            self.on_episode(record, self.metrics)

    def _episode_world(self, episode, learn):
        """(world file, target centres) of an episode: a drawn training world when learning,
        the home world (~world_file) for greedy evaluation."""
        training = self.worlds['training']
        if not learn or not training:
            return self.worlds['home']
        return training[episode_world(self.config['run']['seed'], episode, len(training))]

    def _validation_world(self, index):
        """(world file, target centres) of validation episode `index`; None: ~world_file."""
        validation = self.worlds.get('validation') if self.worlds else None
        return validation[index % len(validation)] if validation else None

    def _run_episode(self, episode, learn, trajectory=None, seed=None, world=None):
        if seed is None:
            stream = TRAIN_SEED_STREAM if learn else EVAL_SEED_STREAM
            seed = episode_seed(self.config['run']['seed'], episode, stream)
        if self.worlds is None:
            obs = self.env.reset(seed)
        else:
            world_file, centres = world or self._episode_world(episode, learn)
            self.features.target_centres = [tuple(c) for c in centres]
            obs = self.env.reset(seed, world_file=world_file)
        wall_start = time.perf_counter()
        sim_start = obs.stamp
        state = self.features.extract(obs)
        epsilon = self.agent.epsilon if learn else 0.0
        terminal_on_timeout = self.config['learning']['terminal_on_timeout']
        steps = 0
        episode_return = 0.0
        q_sum = 0.0
        braked_ticks = 0
        info = {}
        done = False
        while not done:
            if self._stop_requested:
                raise _StopRequested()
            t_act = time.perf_counter()
            action, q_values = self.agent.act(state, greedy=not learn)
            q_sum += float(q_values.max())
            if trajectory is not None:
                x, y, yaw = self.features.base_state(obs)[:3]
                trajectory.append((episode, steps, x, y, yaw, obs.gps_x, obs.gps_y,
                                   obs.mission.next_target, action))
            t_send = time.perf_counter()
            self.env.start_step(action)
            t_ahead = time.perf_counter()
            if learn:
                self.agent.learn_ahead()
            t_env = time.perf_counter()
            obs, reward, done, info = self.env.finish_step()
            t_features = time.perf_counter()
            next_state = self.features.extract(obs)
            steps += 1
            episode_return += reward
            braked_ticks += int(bool(info.get('safety_braked', False)))
            t_learn = time.perf_counter()
            if learn:
                # A timeout is not a property of the state, so it may bootstrap instead.
                terminal = done and (terminal_on_timeout or not info.get('timeout', False))
                self.agent.observe(Transition(state, action, reward, next_state, terminal))
            # Sending is counted as waiting for the environment, learn_ahead() as learning
            # (the environment steps meanwhile, so that wait is what is left of it).
            if learn:
                self.wall_split.add(act=t_send - t_act, env=t_features - t_env + t_ahead - t_send,
                                    features=t_learn - t_features,
                                    learn=time.perf_counter() - t_learn + t_env - t_ahead)
            state = next_state
        if trajectory is not None:
            # Where the last action left the robot (no action follows: -1).
            x, y, yaw = self.features.base_state(obs)[:3]
            trajectory.append((episode, steps, x, y, yaw, obs.gps_x, obs.gps_y,
                               obs.mission.next_target, -1))
        mean_loss = self.agent.end_episode() if learn else float('nan')
        return EpisodeRecord(
            episode=episode, steps=steps, episode_return=float(episode_return),
            success=bool(info.get('success', False)),
            targets_reached=int(info.get('targets_reached', 0)),
            collision=bool(info.get('collision', False)),
            hit_person=bool(info.get('hit_person', False)),
            timeout=bool(info.get('timeout', False)), epsilon=float(epsilon),
            mean_loss=mean_loss, mean_q=q_sum / steps if steps else float('nan'),
            sim_s=float(obs.stamp - sim_start), wall_s=time.perf_counter() - wall_start,
            safety_braked_ticks=braked_ticks,
            robot_caused_contact=bool(info.get('robot_caused_contact', False)),
            contact_speed=float(info.get('contact_speed', 0.0)),
            min_person_separation=float(info.get('min_person_separation', -1.0)))

    # --------------------------------------------------------------- evaluation

    def evaluate(self, episodes=None, checkpoint=None):
        """Greedy (epsilon = 0) episodes without learning; writes eval_episodes.csv/.json.

        Drives `checkpoint` when given, else the run's validation-selected network when it
        has one, else the trained agent in memory, else the run's final (or latest)
        checkpoint. Evaluation seeds are disjoint from the training and validation seeds.
        """
        episodes = self.config['run']['eval_episodes'] if episodes is None else episodes
        selected = os.path.isfile(self.run.selected_checkpoint_path())
        if checkpoint is not None or self.agent is None or selected:
            self._load_for_evaluation(checkpoint)
        else:
            # Right after a finished run the network in memory is final.pt's.
            finished = len(self.metrics) == self.config['run']['episodes'] and \
                os.path.isfile(self.run.final_checkpoint_path())
            self._evaluated = {'checkpoint': 'final.pt' if finished else 'in memory',
                               'episodes_done': len(self.metrics)}
        self.run.create()
        self.run.eval_episodes.rewrite([])
        metrics = RunMetrics()
        trajectory = []
        for episode in range(episodes):
            record = self._run_episode(episode, learn=False, trajectory=trajectory)
            metrics.add(record)
            self.run.eval_episodes.append(record)
            LOG.info('eval %d/%d return %.3f success %s targets %d steps %d', episode + 1,
                     episodes, record.episode_return, record.success, record.targets_reached,
                     record.steps)
        write_trajectory_csv(self.run.file('eval_trajectory.csv'), trajectory)
        summary = dict(metrics.summary(), algorithm=self.config['algorithm'], greedy=True,
                       policy=self._evaluated)
        self.run.write_json('eval_summary.json', summary)
        return metrics

    def _load_for_evaluation(self, checkpoint):
        if checkpoint is None:
            checkpoint = self.run.policy_checkpoint()
            if not os.path.isfile(checkpoint):
                checkpoint = self.run.latest_checkpoint()
            if checkpoint is None:
                raise CheckpointError(self.run.checkpoint_dir, 'no checkpoint to evaluate')
            own_run = True
        else:
            own_run = False
        payload = load_checkpoint(checkpoint)
        self._check_feature_layout(payload, checkpoint)
        if own_run:
            # The run's own network is evaluated with the config it was trained with.
            self._check_resumable_config(payload['config'], checkpoint)
            self._check_environment()
        self._build_agent()
        try:
            self.agent.load_state_dict(payload['agent'])
        except (KeyError, ValueError, RuntimeError) as exc:
            raise CheckpointError(checkpoint, 'does not fit this config: %s' % exc) from None
        self._evaluated = {'checkpoint': os.path.basename(checkpoint),
                           'episodes_done': payload['episodes_done']}

    # --------------------------------------------------------------------- demo

    def drive(self, agent, duration=0.0, episodes=0, policy_path=None):
        """The demo: greedy episodes with a trained `agent` (epsilon 0, nothing stored,
        nothing learnt) until `episodes` episodes (0: no limit), or the end of the first
        episode that finishes once `duration` sim seconds have been driven (0: no limit), or
        a stop (Ctrl-C, SIGTERM, request_stop(): the episode in progress is dropped). Rows go
        to episodes.csv (and `on_episode`) as episodes finish, so the run report reads a
        demo folder like a training one; summary.json says `mode: demo`. Returns a
        TrainResult ('completed' or 'interrupted'; no checkpoint).

        A demo writes only into a folder that is new or holds an earlier demo (replaced): a
        training run's folder is refused (LearnerError), its checkpoints stay."""
        self._prepare_demo_folder()
        self._stop_requested = False
        self.agent = agent
        self.metrics = RunMetrics()
        self._policy_path = policy_path
        driven = 0.0
        status = 'completed'
        previous_handler = self._install_sigterm_handler()
        try:
            episode = 0
            while not episodes or episode < episodes:
                if duration and driven >= duration:
                    break
                record = self._run_episode(episode, learn=False)
                driven += record.sim_s
                self.metrics.add(record)
                self.run.episodes.append(record)
                LOG.info('demo episode %d: return %.3f, %s, targets %d, steps %d, braked ticks '
                         '%d; %.1f s driven', record.episode + 1, record.episode_return,
                         _termination(record), record.targets_reached, record.steps,
                         record.safety_braked_ticks, driven)
                if self.on_episode is not None:
                    self.on_episode(record, self.metrics)
                episode += 1
        except (KeyboardInterrupt, _StopRequested):
            status = 'interrupted'
        finally:
            self._restore_sigterm_handler(previous_handler)
        self._write_demo_summary(status, driven, duration, episodes)
        return TrainResult(status, self.metrics, None)

    def _prepare_demo_folder(self):
        held = self._held_episodes()
        summary = read_json_file(self.run.summary_path) or {}
        if held and summary.get('mode') != 'demo':
            raise LearnerError('%s holds a training run (%s): a demo never writes into one; '
                               'pick another run name (make demo RUN=...)' % (self.run.path, held))
        self.run.clear_outputs()
        self.run.create()
        self.run.write_config(self.config)
        if self.environment is not None:
            self.run.write_json(ENVIRONMENT_FILE, self.environment)
        self.run.episodes.rewrite([])
        # Written at once: a demo killed before its first episode is still known as one.
        self._write_demo_summary('running', 0.0, 0.0, 0)

    def _write_demo_summary(self, status, driven, duration, episodes):
        summary = self.metrics.summary()
        summary.update({
            'status': status, 'mode': 'demo', 'run_name': os.path.basename(self.run.path),
            'algorithm': self.config['algorithm'], 'seed': self.config['run']['seed'],
            'policy': getattr(self, '_policy_path', None), 'sim_s_driven': driven,
            'duration_s': duration, 'episodes_planned': episodes,
            'feature_source': self.features.source,
            'features': list(self.features.names),
        })
        stats = getattr(self.env, 'stats', None)
        if callable(stats):
            summary['env'] = stats()
        self.run.write_json('summary.json', summary)

    # ------------------------------------------------------------------ outputs

    def _write_summary(self, status):
        summary = self.metrics.summary()
        summary.update({
            'status': status, 'run_name': self.config['run']['name'],
            'algorithm': self.config['algorithm'], 'seed': self.config['run']['seed'],
            'episodes_planned': self.config['run']['episodes'],
            'feature_source': self.features.source,
            'prediction_horizon': self.features.prediction_horizon,
            'features': list(self.features.names),
            'wall_time_split': self.wall_split.summary(),
        })
        best = selected_round(self.validation_rounds)
        if best is not None:
            summary['validation'] = {'rounds': len(self.validation_rounds),
                                     'selected': best.to_dict(),
                                     'wall_s_this_process': self.validation_wall_s}
        self.run.write_json('summary.json', summary)

    def _plot(self):
        if not self.config['run']['plot'] or not self.metrics.records:
            return
        from .plots import plot_scores  # matplotlib is slow to import; only load it here
        title = '%s (seed %d)' % (self.config['run']['name'], self.config['run']['seed'])
        plot_scores(self.metrics.returns(), self.run.file('scores.png'), title=title)

    def _install_sigterm_handler(self):
        if not self.handle_signals or threading.current_thread() is not threading.main_thread():
            return None
        return signal.signal(signal.SIGTERM, lambda signum, frame: self.request_stop())

    def _restore_sigterm_handler(self, previous):
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _termination(record):
    if record.success:
        return 'success'
    for flag, word in ((record.hit_person, 'person contact'), (record.collision, 'collision'),
                       (record.timeout, 'timeout')):
        if flag:
            return word
    return 'ended'
