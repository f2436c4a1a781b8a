"""What the learner knows when no complete tick comes within ~step_timeout (ROS-free).

The ROS glue gathers, for each node the learner waits on (the simulator for
`mission/status` and the sensors, the EKF for `ekf/prediction`), whether the master still
lists it, whether it answers its XML-RPC API, and how long ago its last message reached the
learner; plus how long the last complete tick took. `describe_stall` turns that into the
one sentence the learner stops with, so "the simulator is alive but slow" and "the
simulator is gone" read differently.
"""

from dataclasses import dataclass
from typing import Iterable, Optional


@dataclass
class PeerState:
    role: str                       # what it is, e.g. 'simulator_node'
    name: str                       # its ROS name, e.g. '/simulator' ('' = none known)
    registered: bool                # the master still lists it as a publisher of its topic
    responding: bool                # it answered its XML-RPC API (getPid) just now
    last_message_s: Optional[float]  # wall s since its last message reached us (None: never)

    @property
    def gone(self):
        return not self.name or not self.registered or not self.responding


def _seconds(value):
    return '%.1f s' % value


def describe_peer(peer, timeout):
    """One clause per node: gone (and why), or alive and how recently it spoke."""
    who = '%s (%s)' % (peer.role, peer.name) if peer.name else peer.role
    if not peer.name:
        return '%s: no node ever published its topic' % who
    if not peer.registered:
        return '%s is gone (no longer registered with the master)' % who
    if not peer.responding:
        return ('%s is gone or hung (registered with the master, but does not answer its '
                'XML-RPC API)' % who)
    if peer.last_message_s is None:
        return '%s is alive (answers the master) but has sent us nothing yet' % who
    if peer.last_message_s > timeout:
        return ('%s is alive (answers the master) but silent: its last message came %s ago'
                % (who, _seconds(peer.last_message_s)))
    return ('%s is alive and publishing: its last message came %s ago'
            % (who, _seconds(peer.last_message_s)))


def describe_stall(what, timeout, missing: Iterable[str], peers, last_tick_s=None):
    """The learner's error when `what` (e.g. 'tick after 1500000000 ns') did not complete
    within `timeout` wall seconds; `missing`: the topics that tick still lacks."""
    missing = sorted(missing)
    text = 'no complete %s within %s (waiting for %s)' % (
        what, _seconds(timeout), ', '.join(missing) if missing else 'nothing listed')
    peers = list(peers)
    clauses = [describe_peer(p, timeout) for p in peers]
    gone = [p for p in peers if p.gone]
    if gone:
        verdict = '%s gone' % ' and '.join(p.role for p in gone)
    else:
        verdict = 'nothing died: alive but slow'
        if last_tick_s is not None:
            verdict += ' (the last complete tick took %s)' % _seconds(last_tick_s)
        verdict += '; a world this slow needs a longer ~step_timeout'
    return '%s: %s. %s' % (text, verdict, '; '.join(clauses) + '.' if clauses else '')
