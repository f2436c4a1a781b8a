"""Exploration-rate schedules, indexed by episode (the paper decays epsilon per episode)."""


class ExponentialSchedule:
    """epsilon_e = max(minimum, start * decay**e): Table 1's 0.995 per episode."""

    def __init__(self, start=1.0, decay=0.995, minimum=0.01):
        self.start = float(start)
        self.decay = float(decay)
        self.minimum = float(minimum)

    def value(self, episode):
        return max(self.minimum, self.start * self.decay ** episode)


class LinearSchedule:
    """epsilon falls linearly from start to minimum over `episodes`, then stays there."""

    def __init__(self, start=1.0, minimum=0.01, episodes=100):
        self.start = float(start)
        self.minimum = float(minimum)
        self.episodes = int(episodes)

    def value(self, episode):
        fraction = min(1.0, episode / float(self.episodes))
        return self.start + fraction * (self.minimum - self.start)


def epsilon_schedule_from_config(config):
    ecfg = config['epsilon']
    if ecfg['kind'] == 'linear':
        return LinearSchedule(ecfg['start'], ecfg['minimum'], ecfg['linear_episodes'])
    return ExponentialSchedule(ecfg['start'], ecfg['decay'], ecfg['minimum'])
