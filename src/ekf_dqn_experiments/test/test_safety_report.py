import math

from ekf_dqn_experiments import safety_report


def rows(n, person=0, success=0, braked=0):
    out = []
    for i in range(n):
        out.append({'episode': str(i), 'hit_person': int(i < person), 'collision': 0,
                    'success': int(person <= i < person + success), 'timeout': 0,
                    'steps': 100, 'sim_s': 50.0, 'safety_braked': int(i < braked),
                    'safety_braked_ticks': 3 * int(i < braked)})
    return out


def test_metrics_and_comparison():
    off = safety_report.condition_metrics(rows(50, person=10, success=40))
    on = safety_report.condition_metrics(rows(50, person=1, success=47, braked=20))
    assert off['person_collisions'] == 10 and on['person_collisions'] == 1
    assert on['braked_ticks'] == 60
    assert math.isclose(on['success_rate'], 94.0)
    c = safety_report.compare(off, on)
    assert math.isclose(c['person_collision_reduction_pct'], 90.0)
    assert c['goal_met'] is True
    assert c['person_collision_p'] < 0.01
    text = safety_report.markdown({'safety_off': off, 'safety_on': on}, c)
    assert '90 %' in text and '| collisions with people | 10 | 1 |' in text


def test_goal_not_met_when_success_drops():
    off = safety_report.condition_metrics(rows(50, person=10, success=40))
    on = safety_report.condition_metrics(rows(50, person=0, success=30))
    c = safety_report.compare(off, on)
    assert c['goal_met'] is False


def test_standing_hits_count_episodes_that_ended_still():
    episodes = [{'episode': '0', 'hit_person': 1}, {'episode': '1', 'hit_person': 1},
                {'episode': '2', 'hit_person': 0}]
    trajectory = [{'episode': '0', 'x': 0.0, 'y': 0.0}, {'episode': '0', 'x': 0.0, 'y': 0.0},
                  {'episode': '1', 'x': 0.0, 'y': 0.0}, {'episode': '1', 'x': 0.1, 'y': 0.0},
                  {'episode': '2', 'x': 0.0, 'y': 0.0}, {'episode': '2', 'x': 0.0, 'y': 0.0}]
    assert safety_report.standing_hits(episodes, trajectory) == 1


def test_no_collisions_without_the_node_is_not_measurable():
    off = safety_report.condition_metrics(rows(10, success=10))
    c = safety_report.compare(off, off)
    assert math.isnan(c['person_collision_reduction_pct']) and c['goal_met'] is None
