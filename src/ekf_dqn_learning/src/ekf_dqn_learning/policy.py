"""A trained agent as a plain controller: Observation -> action -> (v, omega).

For driving a robot with a trained network where nothing learns and there are no episodes
(a realtime demo, a real robot): load a checkpoint once, then call command(obs) every tick.
"""

from .actions import ActionSet
from .agents import make_agent
from .config import resolve
from .errors import CheckpointError
from .features import FeatureExtractor
from .run_io import load_checkpoint


class GreedyPolicy:

    def __init__(self, config, agent, features, actions):
        self.config = config
        self.agent = agent
        self.features = features
        self.actions = actions

    @classmethod
    def from_checkpoint(cls, path):
        """Rebuild the agent with the config stored in the checkpoint itself."""
        payload = load_checkpoint(path)
        config = resolve(payload['config'], source=path)
        features = FeatureExtractor.from_config(config)
        agent = make_agent(config, features, config['run']['seed'])
        try:
            agent.load_state_dict(payload['agent'])
        except (KeyError, ValueError, RuntimeError) as exc:
            raise CheckpointError(path, 'agent state does not load: %s' % exc) from None
        return cls(config, agent, features, ActionSet.from_config(config))

    def act(self, obs):
        """(action index, q values) of the greedy action for this tick's Observation."""
        return self.agent.act(self.features.extract(obs), greedy=True)

    def command(self, obs):
        """Body twist (v in m/s, omega in rad/s) for nav/cmd_vel."""
        action, _ = self.act(obs)
        return self.actions.twist(action)
