"""learner_node's parameters: unknown names, types and ranges refused with the name."""
import os

import pytest

from ekf_dqn_learning.config import load_config, resolve
from ekf_dqn_learning.errors import ConfigError, ParamError
from ekf_dqn_learning.node_params import (UNSET, check_actions, check_prediction_horizon,
                                          ekf_state_topic,
                                          read_params)

ROOT = os.path.join(os.path.dirname(__file__), '..', '..', '..')
ROBOT = {'wheel_radius': 0.0975, 'wheel_separation': 0.331, 'length': 0.455, 'width': 0.381,
         'height': 0.237, 'mass': 9.0, 'max_wheel_speed': 6.0}
DATUM = {'latitude': 40.4168, 'longitude': -3.7038, 'altitude': 650.0}


def names_of(params, prefix=''):
    for key, value in params.items():
        if isinstance(value, dict):
            yield from names_of(value, prefix + key + '/')
        else:
            yield prefix + key


def read(**params):
    params.setdefault('config', 'dqn.yaml')

    def get(name):
        return params[name]
    return read_params(get, list(names_of(params)))


def test_what_navigation_launch_sets_is_accepted():
    values = read(robot=ROBOT, datum=DATUM, world_file='w.yaml', seed=-1, episodes=0,
                  eval_episodes=-1, evaluate_after_training=True, run_name='', runs_root='/r',
                  resume=False, overwrite=False, mode='train', checkpoint='', safety=False)
    assert values['robot']['max_wheel_speed'] == 6.0 and values['datum'] == DATUM
    assert values['step_timeout'] == 5.0 and values['randomize_start'] is UNSET


@pytest.mark.parametrize('params,named', [
    ({'step_timout': 3.0}, '~step_timout'),
    ({'robot': dict(ROBOT, wheel_radus=0.1)}, '~robot/wheel_radus'),
    ({'datum': dict(DATUM, lat=1.0)}, '~datum/lat'),
    ({'seed': {'value': 3}}, '~seed/value'),
])
def test_unknown_parameters_are_refused_by_name(params, named):
    with pytest.raises(ParamError, match='unknown') as err:
        read(**params)
    assert named in str(err.value)


@pytest.mark.parametrize('params,named,says', [
    ({'seed': -5}, '~seed (navigation.launch seed:=)', '>= 0'),
    ({'episodes': -1}, '~episodes (navigation.launch episodes:=)', '>= 1'),
    ({'eval_episodes': -2}, '~eval_episodes', '>= 0'),
    ({'seed': 2.0}, '~seed', 'integer'),
    ({'step_timeout': 0}, '~step_timeout', '> 0'),
    ({'connect_timeout': 'long'}, '~connect_timeout', 'number'),
    ({'step_timeout': float('nan')}, '~step_timeout', 'finite'),
    ({'resume': 'yes'}, '~resume', 'true/false'),
    ({'mode': 'play'}, '~mode', 'one of'),
    ({'run_name': 42}, '~run_name', 'string'),
    ({'run_name': 'a/b'}, '~run_name', 'folder name'),
    ({'run_name': '..'}, '~run_name', 'folder name'),
    ({'robot': dict(ROBOT, wheel_radius=-0.1)}, '~robot/wheel_radius', '> 0'),
    ({'robot': dict(ROBOT, mass='heavy')}, '~robot/mass', 'number'),
    ({'robot': {'max_wheel_speed': 6.0}}, '~robot/wheel_radius', 'missing'),
    ({'datum': {'latitude': 40.0, 'longitude': -3.0}}, '~datum/altitude', 'missing'),
    ({'datum': dict(DATUM, latitude=91.0)}, '~datum/latitude', '[-90, 90]'),
    ({'datum': 'madrid'}, '~datum', 'mapping'),
])
def test_bad_values_name_the_parameter(params, named, says):
    with pytest.raises(ParamError) as err:
        read(**params)
    assert named in str(err.value) and says in str(err.value)


def test_the_config_parameter_is_required():
    with pytest.raises(ParamError, match='~config'):
        read_params(lambda name: (_ for _ in ()).throw(KeyError(name)), [])


def test_actions_beyond_the_robots_wheel_speed_limit_name_the_action():
    config = resolve({'actions': [[3.0, 3.0], [6.5, 1.0]]})
    with pytest.raises(ConfigError) as err:
        check_actions(config, 'my.yaml', ROBOT['max_wheel_speed'])
    assert err.value.key == 'actions[1]' and 'max_wheel_speed' in str(err.value)
    check_actions(resolve({'actions': [[6.0, -6.0]]}), 'my.yaml', 6.0)


def test_every_shipped_config_fits_the_robot():
    for folder, _, files in os.walk(os.path.join(ROOT, 'config', 'learner')):
        for name in files:
            check_actions(load_config(os.path.join(folder, name)), name,
                          ROBOT['max_wheel_speed'])


def test_a_prediction_horizon_beyond_the_ekfs_is_caught():
    config = resolve({'algorithm': 'ekf_dqn',
                      'features': {'source': 'ekf_prediction', 'prediction_horizon': 3}})
    with pytest.raises(ConfigError) as err:
        check_prediction_horizon(config, 'p3.yaml', 2, '/ekf/prediction/horizon')
    assert err.value.key == 'features.prediction_horizon'
    assert '/ekf/prediction/horizon' in str(err.value)
    check_prediction_horizon(config, 'p3.yaml', 3, '/ekf/prediction/horizon')
    check_prediction_horizon(resolve({}), 'dqn.yaml', 1, '/ekf/prediction/horizon')
    with pytest.raises(ParamError, match='integer'):
        check_prediction_horizon(config, 'p3.yaml', '2', '/ekf/prediction/horizon')


def test_the_state_source_decides_which_ekf_topic_the_learner_waits_for():
    def config(source, horizon):
        return resolve({'algorithm': 'ekf_dqn' if source == 'ekf_prediction' else 'dqn',
                        'features': {'source': source, 'prediction_horizon': horizon}})
    assert ekf_state_topic(config('measured', 1)) is None
    assert ekf_state_topic(config('ekf_prediction', 0)) == 'ekf/odom'
    assert ekf_state_topic(config('ekf_prediction', 1)) == 'ekf/prediction'
    assert ekf_state_topic(config('ekf_prediction', 3)) == 'ekf/prediction'
    # p = 0 needs no prediction at all, whatever the EKF's horizon.
    check_prediction_horizon(config('ekf_prediction', 0), 'p0.yaml', 1, '/ekf/prediction/horizon')


def demo_params(**params):
    def get(name):
        return params[name]
    return read_params(get, list(names_of(params)))


def test_demo_mode_takes_a_policy_and_a_duration_instead_of_a_config():
    values = demo_params(mode='demo', policy='p.pt', duration=20, run_name='demo',
                         robot=ROBOT, datum=DATUM, safety=True)
    assert values['policy'] == 'p.pt' and values['duration'] == 20.0
    assert values['config'] is UNSET
    with pytest.raises(ParamError, match='~policy: required in mode demo'):
        demo_params(mode='demo')
    with pytest.raises(ParamError, match='~config .*not used in mode demo'):
        demo_params(mode='demo', policy='p.pt', config='dqn.yaml')
    with pytest.raises(ParamError, match='~duration: must be >= 0'):
        demo_params(mode='demo', policy='p.pt', duration=-1.0)
    with pytest.raises(ParamError, match='~config .*required'):
        demo_params(mode='train')
