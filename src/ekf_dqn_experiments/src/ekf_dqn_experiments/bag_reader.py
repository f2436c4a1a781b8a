"""Reads a run's rosbag without a ROS master, also when the recording was cut short.

A bag closed normally has an index at its end and is read through it. A bag whose
recorder was killed has no index (or a torn one, when its tail is missing): it is then
indexed again in memory chunk by chunk, as `rosbag reindex` does, and read up to the last
complete chunk; the bag file itself is never written to. Messages are deserialised from the
definitions stored in the bag, so neither the workspace nor ekf_dqn_msgs need be built.
"""

import io
import os


class BagError(Exception):
    """The bag cannot be read at all (missing, not a bag, no complete chunk)."""


class BagReading:
    """What was read: `messages[topic]` = [(receive time ns, message), ...] in bag order,
    and `warnings` (sentences) about what could not be read."""

    def __init__(self, path):
        self.path = path
        self.messages = {}
        self.warnings = []
        self.reindexed = False

    def topic(self, name):
        return self.messages.get(name, [])


class _NoTruncate(io.BufferedReader):
    """A read-only bag file: rosbag's reindex truncates a torn tail, which must not happen
    to the caller's bag. Remembers where it would have cut (the readable length)."""

    readable_bytes = None

    def truncate(self, size=None):
        self.readable_bytes = self.tell() if size is None else size
        return self.readable_bytes


def _normal_name(topic):
    # rosbag record stores the names it was given: "gps/fix" relative, "/clock" absolute.
    return topic[1:] if topic.startswith('/') else topic


def read_bag(path, topics=None):
    """BagReading of `path`, with `topics` given by their relative names (None: every topic).

    Raises BagError when nothing at all can be read from the file.
    """
    import rosbag  # Debian's python3-rosbag; imported here so the rest stays ROS-free
    if not os.path.isfile(path):
        raise BagError('%s: no such bag file' % path)
    reading = BagReading(path)
    total = os.path.getsize(path)
    try:
        bag, stream = _open(rosbag, path, allow_unindexed=False)
        unindexed = False
    except rosbag.ROSBagUnindexedException:
        bag, stream = _open(rosbag, path, allow_unindexed=True)
        unindexed = True
    try:
        if unindexed:
            _reindex(bag, stream, reading, total)
        _read_messages(bag, reading, topics)
    finally:
        bag.close()
    return reading


def _open(rosbag, path, allow_unindexed):
    stream = _NoTruncate(io.FileIO(path, 'r'))
    try:
        return rosbag.Bag(stream, 'r', allow_unindexed=allow_unindexed), stream
    except rosbag.ROSBagUnindexedException:
        stream.close()
        raise
    except (rosbag.ROSBagException, ValueError, OSError) as exc:
        stream.close()
        raise BagError('%s: not a readable rosbag (%s)' % (path, exc or type(exc).__name__))


def _reindex(bag, stream, reading, total):
    import rosbag
    reading.reindexed = True
    try:
        for _ in bag.reindex():
            pass
    except (rosbag.ROSBagException, OSError, ValueError) as exc:
        reading.warnings.append('%s: indexing stopped early (%s)' % (reading.path, exc))
    readable = stream.readable_bytes if stream.readable_bytes is not None else total
    if not bag.get_message_count():
        raise BagError('%s: no index and no complete chunk in its %d bytes (the recording '
                       'was cut before its first chunk was written)' % (reading.path, total))
    reading.warnings.append(
        '%s has no index (its recording was cut short): read it chunk by chunk up to byte %d '
        'of %d; %s' % (reading.path, readable, total,
                       'nothing was lost after that' if readable >= total else
                       'the %d bytes after that (the chunk being written) are lost'
                       % (total - readable)))


def _read_messages(bag, reading, topics):
    import genpy
    import rosbag
    wanted = None if topics is None else {'/' + _normal_name(t) for t in topics} | set(topics)
    count = 0
    try:
        for topic, message, stamp in bag.read_messages(topics=wanted):
            reading.messages.setdefault(_normal_name(topic), []).append((stamp.to_nsec(), message))
            count += 1
    except (rosbag.ROSBagException, genpy.DeserializationError, OSError, ValueError,
            EOFError) as exc:
        reading.warnings.append('%s: reading stopped after %d messages (%s): the rest of the '
                                'bag is not in this report' % (reading.path, count, exc))
