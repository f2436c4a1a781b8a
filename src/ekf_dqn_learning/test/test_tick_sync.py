"""The lockstep tick assembler: complete ticks only, in stamp order, any arrival order."""
import itertools
import os
import threading
import time

import pytest
import yaml

from ekf_dqn_learning.tick_sync import STATUS_TOPIC, SharedTickAssembler, TickAssembler

MANIFEST = ('gps/fix', 'imu/data', 'wheel_odom')


ARRIVALS = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', '..', 'tests',
                        'fixtures', 'lockstep_arrivals.yaml')


def feed(assembler, stamp, topics, manifest=MANIFEST, tick=1):
    for topic in topics:
        if topic == STATUS_TOPIC:
            assembler.add_status(stamp, 'status@%d' % stamp, manifest, tick)
        else:
            assembler.add(topic, stamp, '%s@%d' % (topic, stamp))


def test_tick_is_complete_in_any_arrival_order():
    topics = MANIFEST + (STATUS_TOPIC, 'ekf/prediction')
    for order in itertools.permutations(topics):
        asm = TickAssembler(MANIFEST, ['ekf/prediction'])
        for i, topic in enumerate(order):
            assert asm.take() is None, order[:i]
            feed(asm, 100, [topic])
        tick = asm.take()
        assert tick.stamp_ns == 100
        assert tick.status == 'status@100'
        assert set(tick.messages) == set(MANIFEST) | {'ekf/prediction'}


def test_topics_absent_from_the_manifest_are_not_awaited():
    asm = TickAssembler(MANIFEST)
    feed(asm, 5, ['imu/data', 'wheel_odom', STATUS_TOPIC], manifest=('imu/data', 'wheel_odom'))
    tick = asm.take()
    assert tick is not None and 'gps/fix' not in tick.messages


def test_unused_manifest_topics_are_ignored():
    asm = TickAssembler(['imu/data'])
    feed(asm, 5, ['imu/data', STATUS_TOPIC], manifest=MANIFEST + ('camera/rgb/image_raw',))
    assert asm.take().messages == {'imu/data': 'imu/data@5'}


def test_status_alone_waits_for_listed_topics():
    asm = TickAssembler(MANIFEST)
    feed(asm, 7, [STATUS_TOPIC, 'gps/fix'])
    assert asm.take() is None
    assert asm.missing(7) == {'imu/data', 'wheel_odom'}


def test_required_topic_from_another_node_is_awaited():
    asm = TickAssembler(MANIFEST, ['ekf/prediction'])
    feed(asm, 7, MANIFEST + (STATUS_TOPIC,))
    assert asm.missing(7) == {'ekf/prediction'}
    feed(asm, 7, ['ekf/prediction'])
    assert asm.take().stamp_ns == 7


def test_ticks_come_out_in_stamp_order_and_old_data_is_dropped():
    asm = TickAssembler(MANIFEST)
    feed(asm, 20, MANIFEST + (STATUS_TOPIC,))
    feed(asm, 10, MANIFEST + (STATUS_TOPIC,))
    assert asm.take().stamp_ns == 10
    assert asm.take().stamp_ns == 20
    assert asm.take() is None
    feed(asm, 15, ['gps/fix'])
    assert asm.dropped_stale == 1
    assert asm.pending_stamps() == []


def test_take_after_skips_earlier_ticks():
    asm = TickAssembler(MANIFEST)
    feed(asm, 10, MANIFEST + (STATUS_TOPIC,))
    feed(asm, 20, MANIFEST + (STATUS_TOPIC,))
    assert asm.take(after_ns=10).stamp_ns == 20
    assert asm.pending_stamps() == []


def test_wait_take_times_out_or_gives_up_and_says_what_is_missing():
    asm = SharedTickAssembler(MANIFEST, ['ekf/prediction'])
    feed(asm, 10, MANIFEST + (STATUS_TOPIC,))
    assert asm.wait_take(None, timeout=0.05) is None
    assert asm.wait_take(None, timeout=60.0, give_up=lambda: True) is None
    assert asm.missing_after(None) == {'ekf/prediction'}
    assert asm.missing_after(10) == {STATUS_TOPIC}


def test_the_shared_arrival_table():
    """The table the EKF's assembler is tested against too (one tick rule, two languages)."""
    with open(ARRIVALS) as stream:
        table = yaml.safe_load(stream)
    cases = [c for c in table['cases'] if c.get('only', 'learner') == 'learner']
    assert len(cases) > 5
    topics = ['initialpose', 'gps/fix', 'imu/data', 'wheel_odom']
    for case in cases:
        asm = TickAssembler(topics)
        for i, event in enumerate(case['events']):
            if 'status' in event:
                asm.add_status(event['status'], event, event['sensors'], event['tick'])
            elif 'topic' in event:
                asm.add(event['topic'], event['stamp'], event)
            released = []
            tick = asm.take()
            while tick is not None:
                released.append(tick.stamp_ns)
                tick = asm.take()
            assert released == event.get('expect', []), (case['name'], i)


@pytest.mark.parametrize('first, last', [(MANIFEST, [STATUS_TOPIC]),
                                         ((STATUS_TOPIC, 'gps/fix'), ['imu/data', 'wheel_odom'])])
def test_the_message_that_completes_a_tick_wakes_the_waiting_consumer(first, last):
    # Polling once a minute: a completion that did not wake the consumer would leave it
    # asleep for that minute (the tick comes 0.05 s after the wait starts).
    asm = SharedTickAssembler(MANIFEST)
    feed(asm, 10, first)
    late = threading.Timer(0.05, feed, (asm, 10, last))
    started = time.monotonic()
    late.start()
    tick = asm.wait_take(None, timeout=120.0, poll=60.0)
    late.join()
    assert tick is not None and tick.stamp_ns == 10
    assert time.monotonic() - started < 30.0
