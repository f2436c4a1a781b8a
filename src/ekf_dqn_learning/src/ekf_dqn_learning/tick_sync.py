"""Assembles one lockstep tick from messages that arrive in any order across topics.

ROS 1 orders messages per topic, never across topics, so a consumer of tick k keeps what
arrives keyed by stamp and takes tick k only when it is complete: the simulator's
mission/status for t_k has arrived (its `sensors` list is the tick manifest), every listed
topic the consumer uses has arrived with stamp t_k, and so has every topic the consumer
needs from other nodes (the EKF's prediction, for EKF-DQN). Stamps are integer
nanoseconds, compared exactly; the simulator computes them from integer tick counts.

Which incomplete tick may be dropped is the lockstep tick rule of docs/architecture.md,
shared with the EKF's assembler and tested against the same table of arrival sequences
(tests/fixtures/lockstep_arrivals.yaml).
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
        self._episode_ticks: Dict[int, int] = {}
        self._last_taken_ns: Optional[int] = None
        self.dropped_stale = 0
        self.dropped_incomplete = 0

    def add(self, topic: str, stamp_ns: int, msg: Any) -> None:
        """Stores one message; `topic` is the relative name as the manifest spells it."""
        self._store(topic, stamp_ns, msg)

    def _store(self, topic: str, stamp_ns: int, msg: Any) -> None:
        if self._last_taken_ns is not None and stamp_ns <= self._last_taken_ns:
            self.dropped_stale += 1
            return
        self._pending.setdefault(stamp_ns, {})[topic] = msg

    def add_status(self, stamp_ns: int, status: Any, manifest: Iterable[str],
                   tick: int) -> None:
        """The tick manifest; `tick` is MissionStatus.tick (0: an episode starts)."""
        self._store(STATUS_TOPIC, stamp_ns, status)
        if STATUS_TOPIC in self._pending.get(stamp_ns, {}):
            self._manifests[stamp_ns] = tuple(manifest)
            self._episode_ticks[stamp_ns] = tick

    def missing(self, stamp_ns: int) -> set:
        """Topics tick `stamp_ns` still waits for (the status itself included)."""
        have = self._pending.get(stamp_ns, {})
        if STATUS_TOPIC not in have:
            return {STATUS_TOPIC}
        wanted = (set(self._manifests[stamp_ns]) & self.used_topics) | self.required_topics
        return wanted - set(have)

    def take(self, after_ns: Optional[int] = None) -> Optional[Tick]:
        """The oldest pending tick stamped after `after_ns` once it is complete, or None.

        The caller names `after_ns` when a reply told it which tick comes next (sim/reset's
        stamp); an older incomplete tick is otherwise only dropped as the tick rule says.
        Everything stamped at or before the returned tick is discarded, so memory stays
        bounded by the ticks in flight.
        """
        if after_ns is not None:
            for stamp in [s for s in self._pending if s <= after_ns]:
                self._drop(stamp)
        while self._pending:
            stamps = sorted(self._pending)
            first, later = stamps[0], stamps[1:]
            if not self.missing(first):
                msgs = self._pending[first]
                tick = Tick(first, msgs[STATUS_TOPIC], self._manifests[first],
                            {t: m for t, m in msgs.items() if t != STATUS_TOPIC})
                self._discard_up_to(first)
                return tick
            if first not in self._manifests and any(s in self._manifests for s in later):
                self._drop(first)  # never gets a manifest (e.g. a manual initialpose)
                continue
            complete = [s for s in later if not self.missing(s)]
            if self._last_taken_ns is None and complete:
                self._drop(first)  # joined in the middle of it
                continue
            restart = [s for s in complete if self._episode_ticks.get(s) == 0]
            if restart:
                # A reset superseded every older tick: their missing input will not come.
                for stamp in [s for s in stamps if s < restart[0]]:
                    self._drop(stamp)
                continue
            return None
        return None

    def _drop(self, stamp_ns: int) -> None:
        self.dropped_incomplete += 1
        del self._pending[stamp_ns]
        self._manifests.pop(stamp_ns, None)
        self._episode_ticks.pop(stamp_ns, None)

    def _discard_up_to(self, stamp_ns: int) -> None:
        self._last_taken_ns = stamp_ns
        for stamp in [s for s in self._pending if s <= stamp_ns]:
            del self._pending[stamp]
            self._manifests.pop(stamp, None)
            self._episode_ticks.pop(stamp, None)

    def pending_stamps(self):
        """Stamps with buffered messages, oldest first."""
        return sorted(self._pending)


class SharedTickAssembler(TickAssembler):
    """A TickAssembler filled by message callbacks on other threads and drained by one
    consumer that blocks until the tick it needs is complete."""

    def __init__(self, used_topics: Iterable[str], required_topics: Iterable[str] = ()):
        super().__init__(used_topics, required_topics)
        self._cond = threading.Condition(threading.Lock())

    def add(self, topic: str, stamp_ns: int, msg: Any) -> None:
        with self._cond:
            super().add(topic, stamp_ns, msg)
            self._wake_if_complete(stamp_ns)

    def add_status(self, stamp_ns: int, status: Any, manifest: Iterable[str],
                   tick: int) -> None:
        with self._cond:
            super().add_status(stamp_ns, status, manifest, tick)
            self._wake_if_complete(stamp_ns)

    def _wake_if_complete(self, stamp_ns: int) -> None:
        # take() returns a tick only once one is complete, and only a message can complete
        # one: waking the consumer for every other message (several a tick) would only
        # make it fight the callback threads for the GIL.
        if not self.missing(stamp_ns):
            self._cond.notify_all()

    def wait_take(self, after_ns: Optional[int], timeout: float,
                  give_up: Callable[[], bool] = lambda: False,
                  poll: float = 0.5) -> Optional[Tick]:
        """take(after_ns), waiting up to `timeout` wall seconds; None on time-out or when
        `give_up()` turns true (checked at least every `poll` seconds)."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                tick = self.take(after_ns)
                if tick is not None:
                    return tick
                remaining = deadline - time.monotonic()
                if remaining <= 0 or give_up():
                    return None
                self._cond.wait(min(remaining, poll))

    def missing_after(self, after_ns: Optional[int]) -> set:
        """What the first tick stamped after `after_ns` still waits for."""
        with self._cond:
            pending = [s for s in self.pending_stamps() if after_ns is None or s > after_ns]
            return self.missing(pending[0]) if pending else {STATUS_TOPIC}
