"""The command line the per-spec markdown reports share (scripts/episode_endings.py,
scripts/validation_rounds.py): a spec, a window start (--from), an output file (--out) and
the repository root; exit code 1 when no run is finished, 2 on a bad spec."""

import argparse
import os
import sys

from ekf_dqn_learning.errors import ConfigError

from .report_format import write_spec_markdown
from .run_results import finished_run_count
from .sweep import load_spec


def spec_report_main(argv, doc, root, default_file, heading, body, first_default, first_help):
    """Parses argv, writes `heading` + body(spec, first) to --out (default <results>/
    default_file) and returns the exit code. `doc` is the script's docstring, whose first
    line is the description; errors are prefixed with default_file's stem (the script's
    name)."""
    prog = os.path.splitext(default_file)[0]
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument('spec', help='config/experiments/*.yaml')
    parser.add_argument('--from', dest='first', type=int, default=first_default, help=first_help)
    parser.add_argument('--out', default='',
                        help='output file (default: <results>/%s)' % default_file)
    parser.add_argument('--root', default=root, help='repository root the spec is relative to')
    args = parser.parse_args(argv)
    if args.first < 0:
        parser.error('--from must be >= 0')
    try:
        spec = load_spec(args.spec, args.root)
    except ConfigError as exc:
        print('%s: %s' % (prog, exc), file=sys.stderr)
        return 2
    if finished_run_count(spec) == 0:
        print('%s: no finished run under %s' % (prog, spec.runs_root), file=sys.stderr)
        return 1
    out = args.out or os.path.join(spec.results, default_file)
    write_spec_markdown(out, heading, spec, body(spec, args.first))
    print('wrote %s' % out)
    return 0
