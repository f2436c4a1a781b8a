"""A figure per scenario of the safety suite: the robot's and the people's true paths around
a contact (or the closest pass) with the safety node off and on, from the evaluations'
rosbags, and the distribution of each episode's minimum separation."""

import math
import os
import sys
import warnings

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments import safety_suite as ss  # noqa: E402
from ekf_dqn_experiments.world_drawing import draw_world  # noqa: E402

TOPICS = ['mission/status', 'ground_truth/odom', 'ground_truth/people']  # as recorded
WINDOW_S = 8.0  # seconds of path before the contact (or the closest pass) that are drawn


def _topic(name):
    return name.lstrip('/')


def read_episodes(bag_path):
    """{episode: {'stamps', 'robot' [(x, y)], 'people' [[(x, y)...]], 'names', 'status'}}
    from a run's bag; episodes without a final (done) status are left out. A bag that cannot
    be read whole gives what could be read, with a warning."""
    import rosbag
    episodes, by_stamp, pending = {}, {}, []
    try:
        with rosbag.Bag(bag_path) as bag:
            for topic, msg, _ in bag.read_messages(
                    topics=TOPICS + ['/' + t for t in TOPICS]):
                stamp = msg.header.stamp.to_nsec()
                pending.append((_topic(topic), stamp, msg))
                if _topic(topic) == 'mission/status':
                    by_stamp[stamp] = msg
    except Exception as exc:  # a bag cut short by a kill: keep what was read
        warnings.warn('%s: read up to an error (%s)' % (bag_path, exc))
    for topic, stamp, msg in pending:
        status = by_stamp.get(stamp)
        if status is None:
            continue
        ep = episodes.setdefault(status.episode, {'ticks': {}, 'last': None})
        tick = ep['ticks'].setdefault(stamp, {})
        if topic == 'mission/status':
            tick['status'] = msg
            if ep['last'] is None or stamp > ep['last'][0]:
                ep['last'] = (stamp, msg)
        elif topic == 'ground_truth/odom':
            tick['robot'] = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        else:
            tick['people'] = [(p.position.x, p.position.y) for p in msg.people]
            tick['names'] = [p.name for p in msg.people]
            tick['radii'] = [p.radius for p in msg.people]
    return {k: v for k, v in episodes.items() if v['last'] is not None and v['last'][1].done}


def pick_episode(episodes):
    """The episode to draw: a robot-caused contact first, then any contact, else the
    closest pass. Returns (episode, why) or (None, '')."""
    def rank(item):
        status = item[1]['last'][1]
        return (not status.robot_caused_contact, not status.hit_person,
                status.min_person_separation if status.min_person_separation >= 0 else 1e9)
    if not episodes:
        return None, ''
    number, ep = min(episodes.items(), key=rank)
    status = ep['last'][1]
    why = ('robot-caused contact' if status.robot_caused_contact else
           'contact, person walked into the robot' if status.hit_person else
           'closest pass %.2f m' % status.min_person_separation)
    return ep, why


def draw_episode(axes, world, ep, why, title):
    draw_world(axes, world)
    stamps = sorted(ep['ticks'])
    end = stamps[-1]
    keep = [s for s in stamps if end - s <= WINDOW_S * 1e9]
    robot = np.array([ep['ticks'][s]['robot'] for s in keep if 'robot' in ep['ticks'][s]])
    if len(robot):
        axes.plot(robot[:, 0], robot[:, 1], '-', color='black', lw=2, label='robot')
        axes.plot(robot[-1, 0], robot[-1, 1], 's', color='black', ms=7)
    with_people = [ep['ticks'][s] for s in keep if 'people' in ep['ticks'][s]]
    if with_people:
        tracks = np.array([t['people'] for t in with_people])  # ticks x people x 2
        for i in range(tracks.shape[1]):
            moved = np.ptp(tracks[:, i, 0]) + np.ptp(tracks[:, i, 1]) > 1e-6
            near = len(robot) > 0 and math.dist(tracks[-1, i], robot[-1]) < 2.0
            if not moved and not near:
                continue  # a far, standing person adds nothing here
            line, = axes.plot(tracks[:, i, 0], tracks[:, i, 1], '--', lw=1.5)
            axes.add_patch(plt.Circle(tracks[-1, i], with_people[-1]['radii'][i],
                                      color=line.get_color(), alpha=0.6))
    status = ep['last'][1]
    if status.hit_person and len(robot):
        axes.plot(robot[-1, 0], robot[-1, 1], 'x', color='red', ms=14, mew=3, label='contact')
    axes.set_title('%s\n%s' % (title, why), fontsize=9)


def scenario_figure(suite, scenario, results, path):
    """Writes the scenario's figure to `path`; returns the path relative to the results."""
    with open(suite.world_path(scenario)) as stream:
        world = yaml.safe_load(stream)
    headline = suite.policies[0]
    figure, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    for ax, setting in zip(axes[:2], ss.SETTINGS):
        chosen = None
        for seed in headline.seeds:
            bag = os.path.join(suite.eval_dir(scenario, headline, seed, setting), 'run.bag')
            if os.path.isfile(bag):
                ep, why = pick_episode(read_episodes(bag))
                if ep is not None and (chosen is None or _better(ep, chosen[0])):
                    chosen = (ep, why, seed)
        if chosen is None:
            ax.set_title('%s: no bag' % ss.SETTING_TITLES[setting])
            continue
        draw_episode(ax, world, chosen[0], chosen[1], '%s, %s seed %d (last %.0f s)' % (
            ss.SETTING_TITLES[setting], headline.name, chosen[2], WINDOW_S))
    ax = axes[2]
    for policy in [p for p in suite.policies if p.name in results]:
        for setting, style in zip(ss.SETTINGS, ('--', '-')):
            values = np.sort(results[policy.name][scenario.name][setting]['min_separation_m'])
            if len(values):
                ax.step(values, np.arange(1, len(values) + 1) / len(values), style, where='post',
                        label='%s, %s' % (policy.name, ss.SETTING_TITLES[setting]))
    ax.set_xlabel('minimum separation to a person per episode (m, surface to surface)')
    ax.set_ylabel('fraction of episodes')
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title('%s: minimum separation (ECDF)' % scenario.name, fontsize=9)
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)
    return os.path.relpath(path, suite.results)


def _better(ep, than):
    a, b = ep['last'][1], than['last'][1]
    return (not a.robot_caused_contact, not a.hit_person) < \
        (not b.robot_caused_contact, not b.hit_person)
