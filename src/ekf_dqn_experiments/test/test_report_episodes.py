"""Cutting MissionStatus rows into episodes and naming them by their episodes.csv row."""

import pytest

from ekf_dqn_experiments import episodes


def ticks(sim_episode, count, start_ns, done=True, contact_at=None):
    rows = []
    for k in range(count + 1):
        rows.append({'t': start_ns + k * 10, 'episode': sim_episode, 'tick': k,
                     'collided': k == contact_at, 'hit_person': False,
                     'done': done and k == count, 'termination': 0, 'targets_reached': 0,
                     'reason': ''})
    return rows


def csv_rows(returns, steps):
    return [{'episode': str(i), 'return': repr(r), 'steps': str(s)}
            for i, (r, s) in enumerate(zip(returns, steps))]


def test_a_reset_retry_and_an_evaluation_episode_are_not_training_episodes():
    # sim episode 1: training 0; 2: a reset retried (never finished); 3: training 1;
    # 4: the greedy evaluation after training (no learner/episode).
    mission = (ticks(1, 3, 0) + ticks(2, 0, 100, done=False) + ticks(3, 5, 200, contact_at=5)
               + ticks(4, 2, 400))
    split = episodes.split(mission)
    assert [e.ticks[0]['episode'] for e in split] == [1, 2, 3, 4]
    summaries = [{'t': 30, 'episode': 0}, {'t': 260, 'episode': 1}]
    warnings = episodes.match(split, summaries, csv_rows([1.0, 2.0], [3, 5]))
    assert warnings == []
    assert [e.csv_episode for e in split] == [0, None, 1, None]
    assert [kind for _, kind in split[2].contacts()] == ['wall or obstacle']


def test_a_tick_count_that_disagrees_with_episodes_csv_is_said():
    split = episodes.split(ticks(1, 3, 0))
    warnings = episodes.match(split, [{'t': 30, 'episode': 0}], csv_rows([1.0], [4]))
    assert warnings == ['episode 0: 3 ticks in the bag, 4 steps in episodes.csv']


def test_without_learner_episode_finished_episodes_are_taken_in_order_and_it_is_said():
    split = episodes.split(ticks(1, 3, 0) + ticks(2, 4, 100))
    warnings = episodes.match(split, [], csv_rows([1.0, 2.0], [3, 4]))
    assert [e.csv_episode for e in split] == [0, 1]
    assert len(warnings) == 1 and 'learner/episode' in warnings[0]


def test_the_default_choice_is_first_best_last_without_repeats():
    rows = csv_rows([1.0, 5.0, 5.0, 2.0], [1, 1, 1, 1])
    assert episodes.default_choice(rows, {0, 1, 2, 3}) == [0, 1, 3]
    assert episodes.default_choice(rows, {2, 3}) == [2, 3]
    assert episodes.default_choice(rows, set()) == []


def test_episodes_are_chosen_by_number_and_by_name():
    rows = csv_rows([1.0, 5.0, 2.0], [1, 1, 1])
    assert episodes.parse_choice('last, 0,best,0', rows, {0, 1, 2}) == [2, 0, 1]


@pytest.mark.parametrize('text,named', [
    ('7', 'episode 7 is not in episodes.csv'), ('1', 'episode 1 is not in the bag'),
    ('worst', "'worst' is neither"),
])
def test_a_bad_choice_is_named(text, named):
    with pytest.raises(ValueError, match=named):
        episodes.parse_choice(text, csv_rows([1.0, 5.0, 2.0], [1, 1, 1]), {0, 2})
