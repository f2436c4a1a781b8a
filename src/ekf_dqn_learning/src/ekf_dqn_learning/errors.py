"""Exceptions that name the file (and key) at fault, so a failed run says what to fix."""


class LearnerError(Exception):
    """Base class of every error raised on purpose by ekf_dqn_learning."""


class ConfigError(LearnerError):
    """A learner config file is missing, not valid YAML, or has an unknown or mistyped key."""

    def __init__(self, path, message, key=None):
        self.path = str(path) if path is not None else '<config>'
        self.key = key
        where = self.path if key is None else '%s: key %r' % (self.path, key)
        super().__init__('%s: %s' % (where, message))


class CheckpointError(LearnerError):
    """A checkpoint file is missing, truncated or does not belong to this run."""

    def __init__(self, path, message):
        self.path = str(path)
        super().__init__('%s: %s' % (self.path, message))


class ObservationError(LearnerError):
    """An observation lacks what the configured features need (e.g. EKF predictions)."""


class ParamError(LearnerError):
    """A ROS parameter of learner_node is unknown, mistyped or out of range."""

    def __init__(self, name, message):
        self.name = name
        super().__init__('parameter %s: %s' % (name, message))
