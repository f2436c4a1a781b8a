"""The topics of an rviz config, as the demo's rostest reads them (ROS-free)."""
import os

import pytest

from ekf_dqn_viz.rviz_config import (RvizConfigError, display_topics, fixed_frame,
                                     read_display_topics, silent_topics)

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')
DEMO_RVIZ = os.path.join(ROOT, 'config', 'rviz', 'demo.rviz')

CONFIG = """
Panels: []
Visualization Manager:
  Global Options: {Fixed Frame: map}
  Displays:
    - {Class: rviz/Grid, Name: Grid, Enabled: true}
    - {Class: rviz/Image, Name: Camera, Enabled: true, Image Topic: camera/rgb/image_raw}
    - {Class: rviz/Odometry, Name: EKF, Enabled: true, Topic: ekf/odom}
    - {Class: rviz/Marker, Name: Off, Enabled: false, Marker Topic: viz/off}
    - Class: rviz/Group
      Name: World
      Enabled: true
      Displays:
        - {Class: rviz/MarkerArray, Name: Map, Enabled: true, Marker Topic: viz/world}
"""


def test_enabled_displays_with_a_topic_in_file_order_groups_included():
    topics = display_topics(CONFIG)
    assert [(t.display_class, t.topic) for t in topics] == [
        ('rviz/Image', 'camera/rgb/image_raw'), ('rviz/Odometry', 'ekf/odom'),
        ('rviz/MarkerArray', 'viz/world')]
    assert 'viz/off' in [t.topic for t in display_topics(CONFIG, enabled_only=False)]
    assert fixed_frame(CONFIG) == 'map'


@pytest.mark.parametrize('text', ['just text', 'Visualization Manager: {}',
                                  'Visualization Manager: {Displays: [{Name: x}]}',
                                  'Visualization Manager: {Displays: [{Class: a, Topic: ""}]}'])
def test_what_is_not_an_rviz_config_is_refused(text):
    with pytest.raises(RvizConfigError):
        display_topics(text)


def test_silent_topics_are_the_ones_without_a_message():
    assert silent_topics(['a', 'b', 'c'], {'a': 3, 'c': 0}) == ['b', 'c']
    assert silent_topics(['a'], {'a': 1}) == []


def test_the_demo_config_shows_what_the_demo_promises():
    topics = read_display_topics(DEMO_RVIZ)
    classes = {t.topic: t.display_class for t in topics}
    # map, robot, people, camera image, EKF pose with covariance, safety status
    assert classes == {'viz/world': 'rviz/MarkerArray', 'viz/robot': 'rviz/MarkerArray',
                       'viz/people': 'rviz/MarkerArray', 'camera/rgb/image_raw': 'rviz/Image',
                       'ekf/odom': 'rviz/Odometry', 'viz/safety': 'rviz/Marker'}
    # Relative names: the config works in any namespace the demo runs in.
    assert not [t.topic for t in topics if t.topic.startswith('/')]
    with open(DEMO_RVIZ) as stream:
        assert fixed_frame(stream.read()) == 'map'
