"""Assembles one lockstep tick from messages that arrive in any order across topics.

ROS 1 orders messages per topic, never across topics, so a consumer of tick k keeps what
arrives keyed by stamp and takes tick k only when it is complete: the simulator's
mission/status for t_k has arrived (its `sensors` list is the tick manifest), every listed
topic the consumer uses has arrived with stamp t_k, and so has every topic the consumer
needs from other nodes (the EKF's prediction, for EKF-DQN). Stamps are integer
nanoseconds, compared exactly; the simulator computes them from integer tick counts.
"""

import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, Optional

STATUS_TOPIC = 'mission/status'


@dataclass
class Tick:
    """Every message of one tick that the consumer asked for, by topic."""

    stamp_ns: int
    status: Any
    manifest: tuple
    messages: Dict[str, Any] = field(default_factory=dict)


class TickAssembler:
    """Buffers messages by stamp and hands out complete ticks in stamp order.

    `used_topics`: simulator topics the consumer reads when the manifest lists them.
    `required_topics`: topics from other nodes that must be there for every tick.
    """

    def __init__(self, used_topics: Iterable[str], required_topics: Iterable[str] = ()):
        self.used_topics = frozenset(used_topics)
        self.required_topics = frozenset(required_topics)
        self._pending: Dict[int, Dict[str, Any]] = {}
        self._manifests: Dict[int, tuple] = {}
        self._last_taken_ns: Optional[int] = None
        self.dropped_stale = 0

    def add(self, topic: str, stamp_ns: int, msg: Any) -> None:
        """Stores one message; `topic` is the relative name as the manifest spells it."""
        if self._last_taken_ns is not None and stamp_ns <= self._last_taken_ns:
            self.dropped_stale += 1
            return
        self._pending.setdefault(stamp_ns, {})[topic] = msg

    def add_status(self, stamp_ns: int, status: Any, manifest: Iterable[str]) -> None:
        self.add(STATUS_TOPIC, stamp_ns, status)
        if STATUS_TOPIC in self._pending.get(stamp_ns, {}):
            self._manifests[stamp_ns] = tuple(manifest)

    def missing(self, stamp_ns: int) -> set:
        """Topics tick `stamp_ns` still waits for (the status itself included)."""
        have = self._pending.get(stamp_ns, {})
        if STATUS_TOPIC not in have:
            return {STATUS_TOPIC}
        wanted = (set(self._manifests[stamp_ns]) & self.used_topics) | self.required_topics
        return wanted - set(have)

    def take(self, after_ns: Optional[int] = None) -> Optional[Tick]:
        """The earliest complete tick stamped after `after_ns`, or None.

        Everything stamped at or before the returned tick is discarded, so memory stays
        bounded by the ticks in flight.
        """
        for stamp in sorted(self._pending):
            if after_ns is not None and stamp <= after_ns:
                continue
            if self.missing(stamp):
                continue
            msgs = self._pending[stamp]
            tick = Tick(stamp, msgs[STATUS_TOPIC], self._manifests[stamp],
                        {t: m for t, m in msgs.items() if t != STATUS_TOPIC})
            self._discard_up_to(stamp)
            return tick
        return None

    def _discard_up_to(self, stamp_ns: int) -> None:
        self._last_taken_ns = stamp_ns
        for stamp in [s for s in self._pending if s <= stamp_ns]:
            del self._pending[stamp]
            self._manifests.pop(stamp, None)

    def pending_stamps(self):
        """Stamps with buffered messages, oldest first."""
        return sorted(self._pending)


class SharedTickAssembler(TickAssembler):
    """A TickAssembler filled by message callbacks on other threads and drained by one
    consumer that blocks until the tick it needs is complete."""

    def __init__(self, used_topics: Iterable[str], required_topics: Iterable[str] = ()):
        super().__init__(used_topics, required_topics)
        # Re-entrant: add_status() calls add().
        self._cond = threading.Condition(threading.RLock())

    def add(self, topic: str, stamp_ns: int, msg: Any) -> None:
        with self._cond:
            super().add(topic, stamp_ns, msg)
            self._cond.notify_all()

    def add_status(self, stamp_ns: int, status: Any, manifest: Iterable[str]) -> None:
        with self._cond:
            super().add_status(stamp_ns, status, manifest)

    def wait_take(self, after_ns: Optional[int], timeout: float,
                  give_up: Callable[[], bool] = lambda: False) -> Optional[Tick]:
        """take(after_ns), waiting up to `timeout` wall seconds; None on time-out or when
        `give_up()` turns true (checked at least twice a second)."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                tick = self.take(after_ns)
                if tick is not None:
                    return tick
                remaining = deadline - time.monotonic()
                if remaining <= 0 or give_up():
                    return None
                self._cond.wait(min(remaining, 0.5))

    def missing_after(self, after_ns: Optional[int]) -> set:
        """What the first tick stamped after `after_ns` still waits for."""
        with self._cond:
            pending = [s for s in self.pending_stamps() if after_ns is None or s > after_ns]
            return self.missing(pending[0]) if pending else {STATUS_TOPIC}
