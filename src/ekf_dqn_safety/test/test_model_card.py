"""MODEL_CARD.md's three parts (person_near, person_columns, the person_eval/person_bench
blocks): each writer replaces only its own part (pytest, ROS-free)."""
import os
import shutil
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from ekf_dqn_safety_training import model_card  # noqa: E402

MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'models')


def _info(name, command=None):
    """A committed model's description and ONNX size; `command`, when given, replaces the
    one it was written by."""
    with open(os.path.join(MODELS, name + '.yaml')) as f:
        info = yaml.safe_load(f)
    if command is not None:
        info['command'] = command
    return info, os.path.getsize(os.path.join(MODELS, name + '.onnx'))


def _write_near(card, command='train_classifier.py NEW'):
    model_card.write(str(card), *_info('person_near', command))


def _write_columns(card, command='train_locator.py NEW'):
    model_card.write_columns(str(card), *_info('person_columns', command))


def _append_block(card, tag, body):
    # What card_section.cpp does for a block that is not in the card yet.
    text = card.read_text()
    if model_card.KEPT_SECTIONS_MARKER not in text:
        text += '\n' + model_card.KEPT_SECTIONS_MARKER + '\n'
    card.write_text(text + '\n<!-- begin %s -->\n%s<!-- end %s -->\n' % (tag, body, tag))


def test_the_committed_card_is_what_the_writers_write(tmp_path):
    card = tmp_path / 'MODEL_CARD.md'
    shutil.copy(os.path.join(MODELS, 'MODEL_CARD.md'), str(card))
    committed = card.read_text()
    near, columns, kept = model_card._parts(str(card))
    assert near.startswith('# Model card: person_near')
    assert columns.startswith(model_card.COLUMNS_MARKER)
    assert kept.startswith(model_card.KEPT_SECTIONS_MARKER)
    assert '<!-- begin person_eval -->' in kept and '<!-- begin person_bench -->' in kept
    with open(os.path.join(MODELS, 'person_near.yaml')) as f:
        near_command = yaml.safe_load(f)['command']
    with open(os.path.join(MODELS, 'person_columns.yaml')) as f:
        columns_command = yaml.safe_load(f)['command']
    _write_near(card, near_command)
    assert card.read_text() == committed
    _write_columns(card, columns_command)
    assert card.read_text() == committed


def test_each_writer_keeps_the_other_parts(tmp_path):
    card = tmp_path / 'MODEL_CARD.md'
    shutil.copy(os.path.join(MODELS, 'MODEL_CARD.md'), str(card))
    near, columns, kept = model_card._parts(str(card))

    _write_near(card)
    new_near, columns_after, kept_after = model_card._parts(str(card))
    assert 'train_classifier.py NEW' in new_near and new_near != near
    assert (columns_after, kept_after) == (columns, kept)

    _write_columns(card)
    near_after, new_columns, kept_after = model_card._parts(str(card))
    assert 'train_locator.py NEW' in new_columns and new_columns != columns
    assert (near_after, kept_after) == (new_near, kept)

    _append_block(card, 'person_new', 'new block\n')
    near_after, columns_after, new_kept = model_card._parts(str(card))
    assert (near_after, columns_after) == (new_near, new_columns)
    assert new_kept.startswith(kept) and new_kept.endswith('<!-- end person_new -->\n')

    _write_near(card, 'train_classifier.py AGAIN')
    _write_columns(card, 'train_locator.py AGAIN')
    near_after, columns_after, kept_after = model_card._parts(str(card))
    assert 'AGAIN' in near_after and 'AGAIN' in columns_after
    assert kept_after == new_kept


def test_writers_build_a_card_in_order_from_any_part(tmp_path):
    card = tmp_path / 'MODEL_CARD.md'
    # The person_columns part alone, then the classifier's part goes before it.
    _write_columns(card)
    _write_near(card)
    near, columns, kept = model_card._parts(str(card))
    assert near.startswith('# Model card: person_near') and 'train_locator' not in near
    assert columns.startswith(model_card.COLUMNS_MARKER) and kept == ''
    # A card without person_columns (as before train_locator.py): it goes before the blocks.
    card.write_text(near)
    _append_block(card, 'person_eval', 'eval\n')
    _write_columns(card)
    near_after, columns, kept = model_card._parts(str(card))
    assert near_after.strip() == near.strip()
    assert columns.startswith(model_card.COLUMNS_MARKER)
    assert kept.startswith(model_card.KEPT_SECTIONS_MARKER) and 'eval\n' in kept


def test_the_small_classifiers_card_is_what_the_writer_writes(tmp_path):
    card = tmp_path / 'MODEL_CARD.md'
    model_card.write(str(card), *_info('person_near_small/person_near'))
    with open(os.path.join(MODELS, 'person_near_small', 'MODEL_CARD.md')) as f:
        assert card.read_text() == f.read()
    assert 'first 11 of its 19 feature blocks' in card.read_text()
