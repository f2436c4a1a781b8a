"""The learner's step-timeout message says what it knows: alive but slow, or gone."""
from ekf_dqn_learning.stall import PeerState, describe_stall


def sim(**kw):
    return PeerState(**dict(dict(role='simulator_node', name='/simulator', registered=True,
                                 responding=True, last_message_s=0.4), **kw))


def ekf(**kw):
    return PeerState(**dict(dict(role='ekf_node', name='/ekf', registered=True,
                                 responding=True, last_message_s=0.3), **kw))


def test_alive_but_slow_says_nothing_died_and_how_long_the_last_tick_took():
    text = describe_stall('tick after 5 ns', 5.0, ['mission/status'], [sim(), ekf()],
                          last_tick_s=4.2)
    assert text.startswith('no complete tick after 5 ns within 5.0 s (waiting for '
                           'mission/status): nothing died: alive but slow (the last complete '
                           'tick took 4.2 s)')
    assert 'simulator_node (/simulator) is alive and publishing: its last message came 0.4 s' \
        in text
    assert 'die?' not in text and 'gone' not in text


def test_a_silent_but_answering_node_is_alive():
    text = describe_stall('tick 0 of episode 1', 5.0, ['gps/fix'],
                          [sim(last_message_s=7.5)])
    assert 'alive but slow' in text
    assert 'simulator_node (/simulator) is alive (answers the master) but silent: its last ' \
        'message came 7.5 s ago' in text


def test_a_node_that_is_gone_is_named_as_gone():
    text = describe_stall('tick after 5 ns', 3.0, ['ekf/prediction'],
                          [sim(), ekf(registered=False)])
    assert ': ekf_node gone.' in text
    assert 'ekf_node (/ekf) is gone (no longer registered with the master)' in text
    assert 'simulator_node (/simulator) is alive and publishing' in text
    text = describe_stall('tick after 5 ns', 3.0, ['mission/status'],
                          [sim(responding=False), ekf()])
    assert ': simulator_node gone.' in text
    assert 'does not answer its XML-RPC API' in text
    both = describe_stall('x', 3.0, [], [sim(responding=False), ekf(registered=False)])
    assert ': simulator_node and ekf_node gone.' in both


def test_no_publisher_ever_known():
    text = describe_stall('x', 3.0, ['mission/status'],
                          [PeerState('simulator_node', '', False, False, None)])
    assert 'simulator_node gone' in text and 'no node ever published its topic' in text
