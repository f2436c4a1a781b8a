"""Agents with one interface: act, observe, end_episode, state_dict/load_state_dict."""

from .base import Agent, Transition
from .dqn import DQNAgent, EkfDQNAgent
from .qlearning import GridDiscretiser, QLearningAgent
from ..schedules import epsilon_schedule_from_config

__all__ = ['Agent', 'Transition', 'DQNAgent', 'EkfDQNAgent', 'QLearningAgent',
           'GridDiscretiser', 'make_agent']


def make_agent(config, feature_extractor, seed):
    """The agent the resolved config asks for, sized for `feature_extractor`'s vectors."""
    schedule = epsilon_schedule_from_config(config)
    algorithm = config['algorithm']
    if algorithm == 'qlearning':
        agent = QLearningAgent.from_config(config, feature_extractor.names, schedule, seed)
    else:
        agent_class = EkfDQNAgent if algorithm == 'ekf_dqn' else DQNAgent
        agent = agent_class.from_config(config, feature_extractor.dim, schedule, seed)
    agent.epsilon_per = config['epsilon']['per']
    return agent
