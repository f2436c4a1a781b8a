"""The discrete action set: wheel angular velocities and the body twist they produce."""


class ActionSet:
    """Action index -> (w_l, w_r) in rad/s -> (v, omega) of a differential drive.

    The drive's geometry has no default here: it is config/robot.yaml's (learner_node loads
    it as ~robot), the file the simulator inverts the twist with.
    """

    def __init__(self, wheel_speeds, wheel_radius, wheel_separation):
        self.wheel_speeds = [(float(left), float(right)) for left, right in wheel_speeds]
        if not self.wheel_speeds:
            raise ValueError('the action set is empty')
        self.wheel_radius = float(wheel_radius)
        self.wheel_separation = float(wheel_separation)

    @classmethod
    def from_config(cls, config):
        return cls(config['actions'], config['robot']['wheel_radius'],
                   config['robot']['wheel_separation'])

    def __len__(self):
        return len(self.wheel_speeds)

    def twist(self, index):
        """(v in m/s, omega in rad/s) of action `index`; omega > 0 turns left (REP-103)."""
        left, right = self.wheel_speeds[index]
        v = self.wheel_radius * (left + right) / 2.0
        omega = self.wheel_radius * (right - left) / self.wheel_separation
        return v, omega
