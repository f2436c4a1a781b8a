"""docs/results/safety_suite.md from the suite's results (scripts/safety_suite.py)."""

import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_experiments', 'src'))

from ekf_dqn_experiments import safety_suite as ss  # noqa: E402

ROWS = [('episodes', 'episodes', '%d'),
        ('contacts with people', 'person_contacts', '%d'),
        ('… robot-caused (robot moving toward them > 0.1 m/s)', 'robot_caused_contacts', '%d'),
        ('median minimum separation (m)', 'min_separation_median_m', '%.2f'),
        ('mission success', 'success_rate', '%.0f %%'),
        ('wall / obstacle collisions', 'wall_collisions', '%d'),
        ('timeouts', 'timeouts', '%d'),
        ('mean episode time (sim s)', 'mean_episode_s', '%.1f'),
        ('ticks braked by the safety node', 'braked_ticks', '%d')]


def _fmt(fmt, value):
    return 'n/a' if isinstance(value, float) and math.isnan(value) else fmt % value


def change(reduction, p):
    if math.isnan(reduction):
        return 'none either way' if p == 1.0 else 'n/a (none without the node)'
    word = '%.0f %% fewer' % reduction if reduction >= 0 else '%.0f %% more' % -reduction
    return '%s (Fisher p = %.2g)' % (word, p)


def scenario_section(suite, scenario, results, figure):
    policies = [p for p in suite.policies if p.name in results]
    head = '| | ' + ' | '.join('%s, %s' % (p.name, ss.SETTING_TITLES[s])
                               for p in policies for s in ss.SETTINGS) + ' |'
    lines = ['### %s: %s' % (scenario.name, scenario.description), '',
             head, '|---' * (1 + 2 * len(policies)) + '|']
    for label, key, fmt in ROWS:
        cells = [_fmt(fmt, results[p.name][scenario.name][s][key])
                 for p in policies for s in ss.SETTINGS]
        lines.append('| %s | %s |' % (label, ' | '.join(cells)))
    lines.append('')
    for p in policies:
        c = results[p.name][scenario.name]['comparison']
        low, high = c['success_change_ci95_points']
        lines.append('- %s: contacts with people %s; robot-caused %s; success %+.0f points '
                     '(95 %% interval [%+.0f, %+.0f], Fisher p = %.2g).'
                     % (p.name, change(c['person_contact_reduction_pct'], c['person_contact_p']),
                        change(c['robot_caused_reduction_pct'], c['robot_caused_p']),
                        c['success_change_points'], low, high, c['success_p']))
    lines += ['', '![%s](%s)' % (scenario.name, figure), ''] if figure else ['']
    return '\n'.join(lines)


def summary_table(suite, results):
    p = suite.policies[0]
    lines = ['| scenario | contacts off → on | robot-caused off → on | success off → on | '
             'median min. separation off / on (m) |', '|---|---|---|---|---|']
    for s in suite.scenarios:
        off, on = (results[p.name][s.name][k] for k in ss.SETTINGS)
        lines.append('| %s | %d → %d | %d → %d | %.0f → %.0f %% | %s / %s |' % (
            s.name, off['person_contacts'], on['person_contacts'], off['robot_caused_contacts'],
            on['robot_caused_contacts'], off['success_rate'], on['success_rate'],
            _fmt('%.2f', off['min_separation_median_m']),
            _fmt('%.2f', on['min_separation_median_m'])))
    return '\n'.join(lines)


def training_table(suite, training):
    lines = ['| policy | training success per seed (%) | greedy success on its own world, '
             '20 episodes per seed (%) |', '|---|---|---|']
    for p in suite.policies:
        t = training[p.name]
        lines.append('| %s (%s) | %s | %s |' % (
            p.name, p.label, ', '.join(_fmt('%.1f', v) for v in t['training_success_pct']),
            ', '.join(_fmt('%.0f', v) for v in t['greedy_success_own_world_pct'])))
    return '\n'.join(lines)


def markdown(suite, results, training, figures, command):
    parts = [
        '# Safety scenario suite: the safety node off and on', '',
        'Written by `%s` (`make safety-scenario`). Every scenario of `config/scenarios/` is '
        'driven greedily by the same policies with the safety node off and on, on the same '
        'evaluation episodes (a policy of seed s drives the scenario\'s episodes of evaluation '
        'seed `eval_seed` + s; each cell pools every seed of the policy: %s). '
        'The metrics are ground truth from the simulator '
        '(`MissionStatus`): a contact is any touch between the robot\'s body and a person (it '
        'ends the episode); it is robot-caused when the robot\'s body moved toward the '
        'person faster than 0.1 m/s at the touch, otherwise the person walked into a '
        '(nearly) standing robot. Minimum separation is the smallest surface-to-surface '
        'distance between the robot\'s body and any person in the episode (0 at a contact).'
        % (command, ', '.join('%s %d seeds x %d episodes' % (
            p.name, len(p.seeds), p.episodes_on(suite.scenarios[0])) for p in suite.policies)),
        '',
        'Policies (EKF-DQN(1), default config, report seeds):', '']
    unfinished = ' Not in the tables: its evaluations are not finished.'
    parts += ['- `%s`: %s.%s' % (p.name, p.label, '' if p.name in results else unfinished)
              for p in suite.policies]
    parts += ['', '## Summary: the policy %s' % suite.policies[0].label, '',
              summary_table(suite, results), '',
              '## The policies', '', training_table(suite, training), '',
              '## Scenario by scenario', '']
    parts += [scenario_section(suite, s, results, figures.get(s.name)) for s in suite.scenarios]
    return '\n'.join(parts) + '\n'
