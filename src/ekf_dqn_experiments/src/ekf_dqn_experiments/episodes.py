"""Cuts the bag into episodes and names each by its row of episodes.csv.

The simulator counts every `sim/reset` in MissionStatus.episode, the learner counts the
episodes it finished; the two differ (a retried reset, a resumed run, the greedy evaluation
after training). The learner's EpisodeSummary, published right after an episode's last tick
and before the next reset, links them: it belongs to the last finished simulator episode
that ended at or before its stamp.
"""


class BagEpisode:
    """One simulator episode of the bag: its ticks (MissionStatus rows) and time span."""

    def __init__(self, ticks):
        self.ticks = ticks
        self.start = ticks[0]['t']
        self.end = ticks[-1]['t']
        self.finished = ticks[-1]['done']
        self.csv_episode = None  # the row of episodes.csv, once matched

    @property
    def steps(self):
        return self.ticks[-1]['tick']

    def contacts(self):
        """The ticks with a contact: (row, 'person' | 'wall or obstacle')."""
        out = []
        for row in self.ticks:
            if row['hit_person']:
                out.append((row, 'person'))
            elif row['collided']:
                out.append((row, 'wall or obstacle'))
        return out


def split(mission_rows):
    """[BagEpisode] from MissionStatus rows in stamp order: a new episode starts where the
    simulator's episode counter changes or the tick index starts again."""
    episodes, current = [], []
    for row in mission_rows:
        previous = current[-1] if current else None
        if previous and (row['episode'] != previous['episode'] or row['tick'] <= previous['tick']):
            episodes.append(BagEpisode(current))
            current = []
        current.append(row)
    if current:
        episodes.append(BagEpisode(current))
    return episodes


def match(episodes, summaries, csv_rows):
    """Sets `csv_episode` on the bag episodes that are training episodes of episodes.csv.

    Returns warnings (sentences). Without summaries (learner/episode not in the bag) the
    finished episodes are taken in order as episodes.csv's first rows, which holds for a bag
    recorded from the run's start, and the report says it assumed so.
    """
    warnings = []
    finished = [e for e in episodes if e.finished]
    steps = {int(r['episode']): int(r['steps']) for r in csv_rows}
    if summaries:
        for summary in summaries:
            before = [e for e in finished if e.end <= summary['t'] and e.csv_episode is None]
            if not before:
                warnings.append('learner/episode of episode %d has no finished episode in the '
                                'bag before it' % summary['episode'])
                continue
            before[-1].csv_episode = summary['episode']
    else:
        for episode, row in zip(finished, csv_rows):
            episode.csv_episode = int(row['episode'])
        if finished:
            warnings.append('without learner/episode the bag\'s finished episodes were taken '
                            'as episodes.csv\'s first rows, in order (true for a bag recorded '
                            'from the start of the run)')
    for episode in finished:
        if episode.csv_episode is None:
            continue
        if episode.csv_episode not in steps:
            warnings.append('episode %d of the bag is not in episodes.csv' % episode.csv_episode)
            episode.csv_episode = None
        elif steps[episode.csv_episode] != episode.steps:
            warnings.append('episode %d: %d ticks in the bag, %d steps in episodes.csv'
                            % (episode.csv_episode, episode.steps, steps[episode.csv_episode]))
    return warnings


def default_choice(csv_rows, available):
    """The first, the best (highest return; the earliest of equals) and the last episode of
    episodes.csv among those `available` in the bag, without repeats."""
    rows = [r for r in csv_rows if int(r['episode']) in available]
    if not rows:
        return []
    chosen = []
    for number in (int(rows[0]['episode']), _best(rows), int(rows[-1]['episode'])):
        if number not in chosen:
            chosen.append(number)
    return chosen


def _best(rows):
    return int(max(rows, key=lambda r: (float(r['return']), -int(r['episode'])))['episode'])


def parse_choice(text, csv_rows, available):
    """`--episodes` ("0,4,last", "best", "first,best,last") -> episode numbers; ValueError
    names what is not an episode of the run or not in the bag."""
    numbers = [int(r['episode']) for r in csv_rows]
    present = [r for r in csv_rows if int(r['episode']) in available]
    by_name = {}
    if present:
        by_name = {'first': int(present[0]['episode']), 'last': int(present[-1]['episode']),
                   'best': _best(present)}
    chosen = []
    for item in (part.strip() for part in text.split(',')):
        if item in by_name:
            number = by_name[item]
        elif item.isdigit():
            number = int(item)
        else:
            raise ValueError('--episodes: %r is neither an episode number nor first, best or '
                             'last' % item)
        if number not in numbers:
            raise ValueError('--episodes: episode %d is not in episodes.csv (%d rows)'
                             % (number, len(numbers)))
        if number not in available:
            raise ValueError('--episodes: episode %d is not in the bag (the bag holds %s)'
                             % (number, _ranges(sorted(available)) or 'none'))
        if number not in chosen:
            chosen.append(number)
    return chosen


def _ranges(numbers):
    parts, start = [], None
    for i, n in enumerate(numbers):
        if start is None:
            start = n
        if i + 1 == len(numbers) or numbers[i + 1] != n + 1:
            parts.append('%d' % start if start == n else '%d-%d' % (start, n))
            start = None
    return ', '.join(parts)
