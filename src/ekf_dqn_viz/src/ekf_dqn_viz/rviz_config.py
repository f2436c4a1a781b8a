"""The topics an rviz config (.rviz, YAML) shows, so a test checks the very topics a
viewer sees (tests/demo_topics.test reads config/rviz/demo.rviz with this).

rviz stores each display under `Visualization Manager: Displays:` as a mapping with its
`Class` (rviz/Image, rviz/MarkerArray, ...), `Name`, `Enabled` and its topic under a key
that is `Topic` or ends in ` Topic` (`Image Topic`, `Marker Topic`); groups (rviz/Group)
hold displays of their own. Displays without a topic (Grid, TF) are not listed.
"""

from dataclasses import dataclass

import yaml


class RvizConfigError(Exception):
    """The file is not an rviz config this module can read."""


@dataclass(frozen=True)
class DisplayTopic:
    display_class: str
    name: str
    topic: str


def _is_topic_key(key):
    return isinstance(key, str) and (key == 'Topic' or key.endswith(' Topic'))


def _walk(displays, enabled_only, where):
    found = []
    if not isinstance(displays, list):
        raise RvizConfigError('%s: Displays is not a list' % where)
    for i, display in enumerate(displays):
        if not isinstance(display, dict) or 'Class' not in display:
            raise RvizConfigError('%s: display %d has no Class' % (where, i))
        if enabled_only and display.get('Enabled', True) is False:
            continue
        if 'Displays' in display:
            found += _walk(display['Displays'], enabled_only,
                           '%s/%s' % (where, display.get('Name', i)))
        for key, value in display.items():
            if _is_topic_key(key):
                if not isinstance(value, str) or not value.strip():
                    raise RvizConfigError('%s: display %r has an empty %s'
                                          % (where, display.get('Name', i), key))
                found.append(DisplayTopic(display['Class'], display.get('Name', ''),
                                          value.strip()))
    return found


def display_topics(text, enabled_only=True, where='rviz config'):
    """[DisplayTopic] of the config's (enabled) displays, in file order."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise RvizConfigError('%s: not YAML (%s)' % (where, exc)) from None
    manager = data.get('Visualization Manager') if isinstance(data, dict) else None
    if not isinstance(manager, dict) or 'Displays' not in manager:
        raise RvizConfigError('%s: no Visualization Manager: Displays' % where)
    return _walk(manager['Displays'], enabled_only, where)


def read_display_topics(path, enabled_only=True):
    with open(path) as stream:
        return display_topics(stream.read(), enabled_only, where=path)


def fixed_frame(text):
    data = yaml.safe_load(text)
    return data['Visualization Manager']['Global Options']['Fixed Frame']


def silent_topics(topics, counts):
    """The topics of `topics` that received no message (counts: topic -> messages)."""
    return [t for t in topics if counts.get(t, 0) == 0]
