import os

import pytest

from ekf_dqn_learning.config import DEFAULTS, load_config, resolve
from ekf_dqn_learning.errors import ConfigError

CONFIG_DIR = os.path.join(os.path.dirname(__file__), '..', '..', '..', 'config', 'learner')


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize('name,algorithm,source,horizon', [
    ('paper/dqn.yaml', 'dqn', 'measured', 1),
    ('paper/ekf_dqn_p1.yaml', 'ekf_dqn', 'ekf_prediction', 1),
    ('paper/ekf_dqn_p2.yaml', 'ekf_dqn', 'ekf_prediction', 2),
    ('paper/qlearning.yaml', 'qlearning', 'measured', 1),
])
def test_paper_configs_load_with_paper_defaults(name, algorithm, source, horizon):
    config = load_config(os.path.join(CONFIG_DIR, name))
    assert config['algorithm'] == algorithm
    assert config['features']['source'] == source
    assert config['features']['prediction_horizon'] == horizon
    assert config['run']['episodes'] == 150
    assert not any(config['features'][k] for k in ('heading', 'target_one_hot',
                                                   'target_relative', 'sonar'))
    assert not config['dqn']['target_network'] and config['dqn']['loss'] == 'mse'
    assert config['epsilon']['per'] == 'episode' and not config['run']['randomize_start']
    assert config['actions'] == [[3.0, 3.0], [1.5, 1.0], [1.0, 1.5]]
    assert config['dqn']['hidden_layers'] == [200, 200]
    assert config['dqn']['batch_size'] == 64 and config['dqn']['replay_capacity'] == 6000
    assert config['dqn']['learning_rate'] == 1e-3 and config['epsilon']['decay'] == 0.995
    assert 0.95 <= config['learning']['gamma'] <= 0.99


def _without_state_source(config):
    config = dict(config, algorithm=None, run=dict(config['run'], name=None))
    config['features'] = dict(config['features'], source=None, prediction_horizon=None)
    return config


def test_default_dqn_and_ekf_dqn_differ_only_in_the_state_source():
    dqn = load_config(os.path.join(CONFIG_DIR, 'dqn.yaml'))
    for name, horizon in (('ekf_dqn_p0.yaml', 0), ('ekf_dqn_p1.yaml', 1), ('ekf_dqn_p2.yaml', 2),
                          ('ekf_dqn_p3.yaml', 3)):
        ekf = load_config(os.path.join(CONFIG_DIR, name))
        assert ekf['features']['source'] == 'ekf_prediction'
        assert ekf['features']['prediction_horizon'] == horizon
        assert _without_state_source(ekf) == _without_state_source(dqn)


def test_default_configs_keep_the_paper_network_and_actions():
    paper = load_config(os.path.join(CONFIG_DIR, 'paper', 'dqn.yaml'))
    default = load_config(os.path.join(CONFIG_DIR, 'dqn.yaml'))
    for section in ('actions', 'reward', 'robot'):
        assert default[section] == paper[section]
    for key in ('hidden_layers', 'learning_rate', 'batch_size', 'replay_capacity'):
        assert default['dqn'][key] == paper['dqn'][key]
    assert default['run']['episodes'] == 150 and default['run']['randomize_start']
    assert default['features']['target_relative'] and default['learning']['gamma'] == 0.99


def test_every_shipped_config_loads():
    names = [os.path.join(folder, f) for folder, _, files in os.walk(CONFIG_DIR)
             for f in files if f.endswith('.yaml')]
    assert len(names) >= 20
    for name in names:
        load_config(name)


def test_epsilon_unit_and_target_centres_are_checked(tmp_path):
    with pytest.raises(ConfigError, match='epsilon.per'):
        load_config(write(tmp_path, 'e.yaml', 'epsilon: {per: tick}\n'))
    with pytest.raises(ConfigError, match='target_centres'):
        load_config(write(tmp_path, 't.yaml', 'features: {target_centres: [[1.0]]}\n'))


def test_defaults_are_merged_and_ints_widen_to_floats(tmp_path):
    path = write(tmp_path, 'c.yaml', 'learning: {gamma: 1}\nrun: {seed: 7}\n')
    config = load_config(path)
    assert config['learning']['gamma'] == 1.0 and isinstance(config['learning']['gamma'], float)
    assert config['run']['seed'] == 7
    assert config['dqn'] == DEFAULTS['dqn']


def test_unknown_key_names_file_and_dotted_key(tmp_path):
    path = write(tmp_path, 'bad.yaml', 'dqn:\n  batchsize: 32\n')
    with pytest.raises(ConfigError) as err:
        load_config(path)
    assert err.value.key == 'dqn.batchsize' and path in str(err.value)


def test_mistyped_value_is_rejected(tmp_path):
    path = write(tmp_path, 'bad.yaml', 'dqn:\n  batch_size: "64"\n')
    with pytest.raises(ConfigError, match=r"dqn\.batch_size.*integer"):
        load_config(path)
    path = write(tmp_path, 'bad2.yaml', 'dqn:\n  target_network: 1\n')
    with pytest.raises(ConfigError, match='true/false'):
        load_config(path)


def test_nan_in_a_yaml_file_names_file_and_key(tmp_path):
    path = write(tmp_path, 'nan.yaml', 'reward:\n  target_bonus: .nan\n')
    with pytest.raises(ConfigError) as err:
        load_config(path)
    assert err.value.key == 'reward.target_bonus' and 'nan.yaml' in str(err.value)


def test_malformed_yaml_names_the_file(tmp_path):
    path = write(tmp_path, 'broken.yaml', 'run: {name: [unclosed\n')
    with pytest.raises(ConfigError, match='malformed YAML') as err:
        load_config(path)
    assert 'broken.yaml' in str(err.value)


def test_missing_file_and_non_mapping(tmp_path):
    with pytest.raises(ConfigError, match='not found'):
        load_config(str(tmp_path / 'nope.yaml'))
    with pytest.raises(ConfigError, match='mapping'):
        load_config(write(tmp_path, 'list.yaml', '- 1\n- 2\n'))


def test_extends_chain_and_relative_paths(tmp_path):
    write(tmp_path, 'base.yaml', 'run: {episodes: 20, seed: 3}\n')
    (tmp_path / 'sub').mkdir()
    path = write(tmp_path, 'sub/child.yaml', 'extends: ../base.yaml\nrun: {seed: 4}\n')
    config = load_config(path)
    assert config['run']['episodes'] == 20 and config['run']['seed'] == 4


def test_extends_cycle_is_reported(tmp_path):
    write(tmp_path, 'a.yaml', 'extends: b.yaml\n')
    write(tmp_path, 'b.yaml', 'extends: a.yaml\n')
    with pytest.raises(ConfigError, match='circular'):
        load_config(str(tmp_path / 'a.yaml'))


@pytest.mark.parametrize('override,key', [
    ({'algorithm': 'ppo'}, 'algorithm'),
    ({'learning': {'gamma': 1.5}}, 'learning.gamma'),
    ({'dqn': {'loss': 'l1'}}, 'dqn.loss'),
    ({'actions': [[1.0, 2.0, 3.0]]}, 'actions[0]'),
    ({'algorithm': 'ekf_dqn'}, 'features.source'),
    ({'features': {'source': 'ekf_prediction'}}, 'features.source'),
    ({'algorithm': 'qlearning', 'features': {'source': 'ekf_prediction'}}, 'features.source'),
    ({'qlearning': {'bins': [4, 4]}}, 'qlearning.bins'),
    ({'qlearning': {'state_features': ['x', 'z', 'v']}}, 'qlearning.state_features'),
    ({'qlearning': {'state_features': ['x', 'y', 'target_distance']}}, 'qlearning.state_features'),
    ({'qlearning': {'state_features': ['x', 'y', 'target_4']},
      'features': {'target_one_hot': True}}, 'qlearning.state_features'),
    ({'run': {'episodes': 0}}, 'run.episodes'),
    ({'reward': {'target_bonus': float('nan')}}, 'reward.target_bonus'),
    ({'dqn': {'learning_rate': float('inf')}}, 'dqn.learning_rate'),
    ({'features': {'position_center': [0.0, float('nan')]}}, 'features.position_center[1]'),
    ({'dqn': {'double_dqn': True, 'target_network': False}}, 'dqn.double_dqn'),
    ({'dqn': {'batch_size': 65, 'replay_capacity': 64}}, 'dqn.batch_size'),
    ({'dqn': {'learning_starts': 100, 'replay_capacity': 64}}, 'dqn.learning_starts'),
    ({'run': {'keep_checkpoint_every': 0}}, 'run.keep_checkpoint_every'),
])
def test_semantic_checks_name_the_key(override, key):
    with pytest.raises(ConfigError) as err:
        resolve(override)
    assert err.value.key == key


def test_a_batch_as_large_as_the_memory_is_fine_and_qlearning_has_none():
    resolve({'dqn': {'batch_size': 64, 'replay_capacity': 64}})
    resolve({'algorithm': 'qlearning', 'dqn': {'batch_size': 65, 'replay_capacity': 64}})
