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
    ('dqn.yaml', 'dqn', 'measured', 1),
    ('ekf_dqn_p1.yaml', 'ekf_dqn', 'ekf_prediction', 1),
    ('ekf_dqn_p2.yaml', 'ekf_dqn', 'ekf_prediction', 2),
    ('qlearning.yaml', 'qlearning', 'measured', 1),
])
def test_shipped_configs_load_with_paper_defaults(name, algorithm, source, horizon):
    config = load_config(os.path.join(CONFIG_DIR, name))
    assert config['algorithm'] == algorithm
    assert config['features']['source'] == source
    assert config['features']['prediction_horizon'] == horizon
    assert config['run']['episodes'] == 150
    assert config['actions'] == [[3.0, 3.0], [1.5, 1.0], [1.0, 1.5]]
    assert config['dqn']['hidden_layers'] == [200, 200]
    assert config['dqn']['batch_size'] == 64 and config['dqn']['replay_capacity'] == 6000
    assert config['dqn']['learning_rate'] == 1e-3 and config['epsilon']['decay'] == 0.995
    assert 0.95 <= config['learning']['gamma'] <= 0.99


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
    ({'run': {'episodes': 0}}, 'run.episodes'),
    ({'reward': {'target_bonus': float('nan')}}, 'reward.target_bonus'),
    ({'dqn': {'learning_rate': float('inf')}}, 'dqn.learning_rate'),
    ({'features': {'position_center': [0.0, float('nan')]}}, 'features.position_center[1]'),
    ({'dqn': {'double_dqn': True, 'target_network': False}}, 'dqn.double_dqn'),
])
def test_semantic_checks_name_the_key(override, key):
    with pytest.raises(ConfigError) as err:
        resolve(override)
    assert err.value.key == key
