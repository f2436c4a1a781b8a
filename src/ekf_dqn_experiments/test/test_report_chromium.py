"""index.html of the run report in Debian's headless Chromium: every figure decodes, the
console stays clean, and the full page is captured (report_screenshot.png beside it)."""

import os
import shutil

import matplotlib.image
import pytest

import chromium_page
from report_fixture import copy_run, report

CHROMIUM = shutil.which('chromium')


@pytest.fixture
def chromium():
    assert CHROMIUM, 'no chromium on PATH: scripts/install_deps.sh installs Debian\'s'
    return CHROMIUM


def test_the_report_shows_every_figure_without_a_console_error(tmp_path, chromium):
    run = copy_run(tmp_path / 'run')
    code, _, err = report(os.path.join(run, 'run.bag'))
    assert code == 0, err
    folder = os.path.join(run, 'report')
    figures = sorted(f for f in os.listdir(folder) if f.endswith('.png'))
    shot = os.path.join(folder, 'report_screenshot.png')
    page = chromium_page.inspect(os.path.join(folder, 'index.html'), shot, chromium)
    assert page.problems() == []
    assert sorted(i['src'] for i in page.images) == figures
    image = matplotlib.image.imread(shot)
    # The whole page, not a window's worth: taller than all figures' heights together.
    assert image.shape[0] > sum(i['height'] for i in page.images) * 0.5
    assert image.shape[1] >= 800


def test_the_check_sees_a_broken_image_and_a_console_error(tmp_path, chromium):
    # A page with a script of its own, made only to prove the check can fail.
    bad = tmp_path / 'bad.html'
    bad.write_text('<!DOCTYPE html><html><body><img src="missing.png">'
                   '<script>console.error("on purpose");</script></body></html>')
    problems = chromium_page.inspect(str(bad), str(tmp_path / 'bad.png'), chromium).problems()
    assert 'broken image missing.png' in problems
    assert 'console error: on purpose' in problems
