"""A trained agent as a plain controller, and the policy file that holds one.

A *policy file* keeps what acting greedily needs: the config the agent was trained with, the
names of its state features and the agent's greedy part (the online network's weights, or
the Q-table), nothing else: no replay memory, optimiser or RNG state (a 150-episode
checkpoint is ~1.6 MB, its policy ~0.18 MB). Tensors, strings and integers only (the
config and the source as JSON text: torch 1.13's weights-only unpickler refuses Python
floats), so it loads with torch.load(weights_only=True): loading one runs no pickled code.
`export_policy` writes one from a run's checkpoint (scripts/export_policy.py);
`read_policy` reads a policy file or a whole checkpoint alike.

For driving a robot with a trained network where nothing learns (`make demo`, a real
robot): `GreedyPolicy.from_file(path)` once, then `command(obs)` every tick.
"""

import json
import os
import pickle

import torch

from .actions import ActionSet
from .agents import make_agent
from .config import resolve
from .errors import CheckpointError
from .features import FeatureExtractor
from .run_io import CHECKPOINT_FORMAT, load_checkpoint

POLICY_FORMAT = 'ekf_dqn_learning-policy-1'


class PolicyFile:
    """A policy read from a policy file or a checkpoint: its config (as stored, resolve()
    it before use), feature names (None when a checkpoint predates them) and the agent's
    greedy state (`Agent.policy_state_dict()`)."""

    def __init__(self, path, config, feature_names, agent_state, kind, source=None):
        self.path = path
        self.config = config
        self.feature_names = feature_names
        self.agent_state = agent_state
        self.kind = kind            # 'policy' or 'checkpoint'
        self.source = source or {}  # policy files: where it was exported from

    @property
    def algorithm(self):
        return self.config.get('algorithm')

    def build_agent(self, config, features):
        """The agent of `config` (resolved; its state layout `features`) with this policy
        loaded; CheckpointError when the file's network cannot drive with that layout."""
        if self.feature_names is not None and list(self.feature_names) != list(features.names):
            raise CheckpointError(self.path, 'was trained on the state %s, this config builds '
                                  '%s' % (list(self.feature_names), list(features.names)))
        agent = make_agent(config, features, config['run']['seed'])
        try:
            agent.load_policy_state_dict(self.agent_state)
        except (KeyError, ValueError, RuntimeError, AttributeError) as exc:
            raise CheckpointError(self.path, 'agent state does not load: %s' % exc) from None
        return agent


def _agent_class(algorithm):
    from .agents import DQNAgent, EkfDQNAgent, QLearningAgent
    return {'dqn': DQNAgent, 'ekf_dqn': EkfDQNAgent, 'qlearning': QLearningAgent}.get(algorithm)


def read_policy(path):
    """PolicyFile of a policy file or of a checkpoint (checkpoints/final.pt of a run);
    CheckpointError names the file when it is missing or neither."""
    if not path or not os.path.isfile(path):
        raise CheckpointError(path or '<none>', 'policy file not found')
    try:
        payload = torch.load(path, map_location='cpu', weights_only=True)
    except pickle.UnpicklingError:
        payload = None  # numpy arrays and RNG states: a whole checkpoint (or garbage)
    except Exception as exc:  # torch raises several types for truncated/garbage files
        raise CheckpointError(path, 'unreadable policy file (%s: %s)'
                              % (type(exc).__name__, exc)) from None
    if isinstance(payload, dict) and payload.get('format') == POLICY_FORMAT:
        try:
            config = json.loads(payload['config'])
            source = json.loads(payload.get('source', '{}'))
            names, agent_state = payload['feature_names'], payload['agent']
        except KeyError as exc:
            raise CheckpointError(path, 'policy file lacks %s' % exc) from None
        except (TypeError, ValueError) as exc:
            raise CheckpointError(path, 'policy file with a broken config (%s)' % exc) from None
        return PolicyFile(path, config, names, agent_state, 'policy', source)
    if payload is not None and not (isinstance(payload, dict) and
                                    payload.get('format') == CHECKPOINT_FORMAT):
        raise CheckpointError(path, 'neither a policy file (format %r) nor a checkpoint'
                              % POLICY_FORMAT)
    payload = load_checkpoint(path)
    agent_class = _agent_class(payload['config'].get('algorithm'))
    if agent_class is None:
        raise CheckpointError(path, 'unknown algorithm %r' % payload['config'].get('algorithm'))
    try:
        state = agent_class.policy_state_from_full(payload['agent'])
    except (KeyError, TypeError) as exc:
        raise CheckpointError(path, 'agent state lacks %s' % exc) from None
    return PolicyFile(path, payload['config'], payload.get('feature_names'), state,
                      'checkpoint', {'checkpoint': os.path.abspath(path),
                                     'episodes_done': payload['episodes_done']})


def export_policy(checkpoint_path, out_path, note=''):
    """Write the policy file of a checkpoint (or re-export a policy file); returns it."""
    policy = read_policy(checkpoint_path)
    config = resolve(policy.config, source=checkpoint_path)
    features = FeatureExtractor.from_config(config)
    # Built once so that what is written is known to load into this config's agent.
    agent = policy.build_agent(config, features)
    source = dict(policy.source, note=note) if note else dict(policy.source)
    payload = {'format': POLICY_FORMAT, 'config': json.dumps(policy.config, sort_keys=True),
               'feature_names': list(features.names), 'agent': agent.policy_state_dict(),
               'source': json.dumps(source, sort_keys=True)}
    tmp = out_path + '.tmp'
    torch.save(payload, tmp)
    os.replace(tmp, out_path)
    return read_policy(out_path)


class GreedyPolicy:

    def __init__(self, config, agent, features, actions):
        self.config = config
        self.agent = agent
        self.features = features
        self.actions = actions

    @classmethod
    def from_file(cls, path):
        """Rebuild the agent with the config stored in the policy file or checkpoint."""
        policy = read_policy(path)
        config = resolve(policy.config, source=path)
        features = FeatureExtractor.from_config(config)
        return cls(config, policy.build_agent(config, features), features,
                   ActionSet.from_config(config))

    from_checkpoint = from_file

    def act(self, obs):
        """(action index, q values) of the greedy action for this tick's Observation."""
        return self.agent.act(self.features.extract(obs), greedy=True)

    def command(self, obs):
        """Body twist (v in m/s, omega in rad/s) for nav/cmd_vel."""
        action, _ = self.act(obs)
        return self.actions.twist(action)
