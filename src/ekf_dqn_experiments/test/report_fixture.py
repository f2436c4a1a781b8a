"""The recorded run of tests/fixtures/report_run/ (tests/fixtures/make_report_run.py) copied
into a test's folder, scripts/run_report_bag.py run on it, and the page it writes read."""

import contextlib
import functools
import importlib.util
import io
import os
import shutil
from html.parser import HTMLParser

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
FIXTURE = os.path.join(ROOT, 'tests', 'fixtures', 'report_run')
SCRIPT = os.path.join(ROOT, 'scripts', 'run_report_bag.py')


def copy_run(target):
    shutil.copytree(FIXTURE, str(target))
    return str(target)


@functools.lru_cache(maxsize=None)
def _script():
    """The report script as a module, loaded once: a process of its own per case spent
    about 1.5 s of CPU importing matplotlib, scipy and rosbag before it read the bag."""
    spec = importlib.util.spec_from_file_location('run_report_bag', SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def report(bag, *args):
    """(exit code, stdout, stderr) of the report script's main() on `bag`, in this process
    (the `make report` tests run it as a process of its own)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = _script().main([str(bag)] + [str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


def rewrite_without(source, target, topic):
    """A copy of the bag `source` without `topic`."""
    import rosbag
    with rosbag.Bag(source) as bag_in, rosbag.Bag(target, 'w') as bag_out:
        for name, message, stamp in bag_in.read_messages():
            if name.lstrip('/') != topic:
                bag_out.write(name, message, stamp)


class Page(HTMLParser):
    """The tables (lists of rows of cell texts) and image sources of index.html."""

    def __init__(self, path):
        super().__init__()
        self.tables, self.images, self._row, self._cell = [], [], None, None
        with open(path, encoding='utf-8') as stream:
            self.text = stream.read()
        self.feed(self.text)

    def handle_starttag(self, tag, attrs):
        if tag == 'table':
            self.tables.append([])
        elif tag == 'tr':
            self._row = []
        elif tag in ('td', 'th'):
            self._cell = ''
        elif tag == 'img':
            self.images.append(dict(attrs)['src'])

    def handle_endtag(self, tag):
        if tag in ('td', 'th'):
            self._row.append(self._cell.strip())
            self._cell = None
        elif tag == 'tr':
            self.tables[-1].append(self._row)

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data

    def table(self, first_header):
        return next(t for t in self.tables if t[0][0] == first_header)

    def facts(self, index):
        """The what/value tables: 0 the run's, 1.. the drawn episodes'."""
        return [dict(t[1:]) for t in self.tables if t[0] == ['what', 'value']][index]
