import math
import os

import pytest

from ekf_dqn_experiments import safety_suite as ss
from ekf_dqn_learning.errors import ConfigError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
SUITE = os.path.join(ROOT, 'config', 'experiments', 'safety_suite.yaml')


def test_committed_suite_has_every_scenario_the_issue_asks_for():
    suite = ss.load_suite(SUITE, ROOT)
    assert {'crossing_blind', 'crossing_social', 'crossing_distracted', 'dart_out', 'standing',
            'crowd'} <= {s.name for s in suite.scenarios}
    for s in suite.scenarios:
        for p in suite.policies:
            assert p.episodes_on(s) * len(p.seeds) >= 50, (s.name, p.name)
    crowd = suite.scenario('crowd')
    assert sum(p.get('mode') == 'social' for p in crowd.people) >= 6
    distracted = suite.scenario('crossing_distracted')
    assert {p['attention'] for p in distracted.people if p.get('mode') == 'social'} == {0.2}
    people = suite.policies[1]
    assert people.safety and people.scenario


def test_compose_world_replaces_only_the_people():
    suite = ss.load_suite(SUITE, ROOT)
    blind = ss.compose_world(suite.scenario('crossing_blind'))
    social = ss.compose_world(suite.scenario('crossing_social'))
    assert [p['name'] for p in blind['people']][:2] == ['man_by_black', 'walker_leg1']
    assert blind['people'][1]['mode'] == 'reverse'
    assert social['people'][1]['mode'] == 'social'
    assert social['walls'] == blind['walls'] and social['targets'] == blind['targets']
    assert social['start'] == blind['start'] and social['name'] == 'crossing_social'


@pytest.mark.parametrize('text, key', [
    ('world: config/worlds/track.yaml\ncolour: 1\n', None),
    ('people: []\n', 'world'),
    ('world: config/worlds/nowhere.yaml\n', 'world'),
    ('world: config/worlds/track.yaml\npeople: {a: 1}\n', 'people'),
    ('world: config/worlds/track.yaml\npeople_yield: maybe\n', 'people_yield'),
    ('world: config/worlds/track.yaml\nepisodes: 0\n', 'episodes'),
])
def test_bad_scenarios_are_refused_by_name(tmp_path, text, key):
    path = tmp_path / 'bad.yaml'
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        ss.load_scenario(str(path), ROOT)
    assert 'bad.yaml' in str(err.value)
    if key:
        assert key in str(err.value)


STUDY = os.path.join(ROOT, 'config', 'experiments', 'safety_study')


def test_study_variants_share_policies_and_node_off_runs():
    base = ss.load_suite(os.path.join(STUDY, 'baseline.yaml'), ROOT)
    variant = ss.load_suite(os.path.join(STUDY, 'approach0.yaml'), ROOT)
    # Each pins the node it was run with (turn_away_speed came after the study).
    assert base.safety_params == {'ssm': {'person_approach_speed': 0.5, 'turn_away_speed': 0.0}}
    assert variant.safety_params == {'ssm': {'person_approach_speed': 0.0,
                                             'turn_away_speed': 0.0}}
    assert base.locator == variant.locator == 'near'
    assert variant.safety_params_path().startswith(variant.runs_root)
    scenario, policy = variant.scenarios[0], variant.policies[0]
    seed = policy.seeds[0]
    assert variant.policy_dir(policy, seed) == base.policy_dir(policy, seed)
    assert variant.eval_dir(scenario, policy, seed, 'safety_off') == \
        base.eval_dir(scenario, policy, seed, 'safety_off')
    assert variant.eval_dir(scenario, policy, seed, 'safety_on') != \
        base.eval_dir(scenario, policy, seed, 'safety_on')
    # The study keeps to the study seeds, apart from the report seeds of the suite.
    assert not set(policy.seeds) & set(ss.load_suite(SUITE, ROOT).policies[0].seeds)


def test_the_main_suite_keeps_everything_under_its_runs_root():
    suite = ss.load_suite(SUITE, ROOT)
    p = suite.policies[0]
    for path in (suite.policy_dir(p, 0), suite.eval_dir(suite.scenarios[0], p, 0, 'safety_off')):
        assert path.startswith(suite.runs_root)


@pytest.mark.parametrize('extra, key', [
    ('safety_params: [1, 2]\n', 'safety_params'),
    ('locator: ssd\n', 'locator'),
])
def test_bad_study_keys_are_refused_by_name(tmp_path, extra, key):
    path = tmp_path / 'study.yaml'
    path.write_text(open(os.path.join(STUDY, 'baseline.yaml')).read() + extra)
    with pytest.raises(ConfigError) as err:
        ss.load_suite(str(path), ROOT)
    assert key in str(err.value)


def test_a_policy_trained_with_the_node_is_not_shared(tmp_path):
    path = tmp_path / 'study.yaml'
    # baseline.yaml ends with its policies list: one more policy, trained with the node.
    path.write_text(open(os.path.join(STUDY, 'baseline.yaml')).read() +
                    '  - {name: people, algo: ekf_dqn_p1, seeds: [100], '
                    'scenario: crossing_social, safety: true}\n')
    with pytest.raises(ConfigError) as err:
        ss.load_suite(str(path), ROOT)
    assert 'shared_root' in str(err.value)


def rows(n, contacts=0, caused=0, success=0, separation=0.5):
    out = []
    for i in range(n):
        hit = i < contacts
        out.append({'hit_person': int(hit), 'robot_caused_contact': int(i < caused),
                    'contact_speed': 0.3 if i < caused else 0.0, 'collision': 0,
                    'success': int(contacts <= i < contacts + success), 'timeout': 0,
                    'sim_s': 20.0, 'safety_braked': 0, 'safety_braked_ticks': 0,
                    'min_person_separation': 0.0 if hit else separation + 0.01 * i})
    return out


def test_cell_metrics_and_comparison():
    off = ss.cell_metrics(rows(50, contacts=20, caused=15, success=25))
    on = ss.cell_metrics(rows(50, contacts=4, caused=1, success=30, separation=0.8))
    assert off['person_contacts'] == 20 and off['robot_caused_contacts'] == 15
    # 20 contacts at 0, then 0.70 ... 0.99: the middle pair is 0.74 and 0.75.
    assert off['min_separation_median_m'] == pytest.approx(0.745)
    assert math.isclose(on['success_rate'], 60.0)
    c = ss.compare(off, on)
    assert c['person_contact_reduction_pct'] == pytest.approx(80.0)
    assert c['robot_caused_reduction_pct'] == pytest.approx(100 * 14 / 15)
    assert c['person_contact_p'] < 0.001
    assert c['success_change_points'] == pytest.approx(10.0)
    low, high = c['success_change_ci95_points']
    assert low < 10.0 < high
    # A world without people: every minimum separation is -1 and is left out.
    empty = ss.cell_metrics([dict(r, min_person_separation=-1.0) for r in rows(5)])
    assert math.isnan(empty['min_separation_median_m'])


def test_difference_interval_matches_newcombe():
    # Newcombe (1998), Table II, example (a): 56/70 - 48/80 = 0.2, method 10.
    low, high = ss.difference_ci(48, 80, 56, 70)
    assert low == pytest.approx(0.0524, abs=1e-4) and high == pytest.approx(0.3339, abs=1e-4)


def test_summary_json_has_the_shape_the_issue_names(tmp_path):
    suite = ss.load_suite(SUITE, ROOT)
    cell = {s: ss.cell_metrics(rows(50, contacts=5)) for s in ss.SETTINGS}
    cell['comparison'] = ss.compare(cell['safety_off'], cell['safety_on'])
    results = {p.name: {s.name: cell for s in suite.scenarios} for p in suite.policies}
    data = ss.summary_json(suite, results, 'track', 'cmd', ROOT)
    for name in ('crossing_blind', 'crowd'):
        for setting in ss.SETTINGS:
            m = data['scenarios'][name][setting]
            assert set(m) >= {'episodes', 'person_contacts', 'robot_caused_contacts',
                              'min_separation_median_m', 'success_rate', 'wall_collisions',
                              'mean_episode_s'}
    assert data['suite'] == 'config/experiments/safety_suite.yaml'
    assert set(data['policies']) == {'track', 'people'}


def test_an_evaluation_counts_as_done_only_for_the_network_it_drove(tmp_path):
    import json
    from ekf_dqn_learning.run_io import CSV_COLUMNS
    run = tmp_path / 'cell'
    run.mkdir()
    (run / 'eval_episodes.csv').write_text(','.join(CSV_COLUMNS) + '\n' + '\n'.join(
        ','.join(['0'] * len(CSV_COLUMNS)) for _ in range(3)) + '\n')
    assert not ss.eval_complete(str(run), 3)  # no eval_summary.json yet
    (run / 'eval_summary.json').write_text(json.dumps({'episodes': 3}))
    # Written before eval_summary.json named its network: it drove final.pt.
    assert ss.eval_complete(str(run), 3) and not ss.eval_complete(str(run), 4)
    assert ss.eval_complete(str(run), 3, '/runs/p/checkpoints/final.pt')
    assert not ss.eval_complete(str(run), 3, '/runs/p/checkpoints/selected.pt')
    (run / 'eval_summary.json').write_text(json.dumps(
        {'episodes': 3, 'policy': {'checkpoint': 'selected.pt', 'episodes_done': 140}}))
    assert ss.eval_complete(str(run), 3, '/runs/p/checkpoints/selected.pt')
    assert not ss.eval_complete(str(run), 3, '/runs/p/checkpoints/final.pt')


def test_every_network_backend_names_a_node_locator_and_a_model_that_is_there():
    backends = ss.network_backends(ROOT)
    assert {'near', 'near_small', 'columns'} <= set(backends)
    for name, (locator, model) in backends.items():
        assert locator in ('near', 'columns'), name
        assert os.path.isfile(model), model
