#!/usr/bin/env python3
"""Runs catkin_lint, flake8 and clang-format over the repository.

Prints every finding and exits non-zero if any tool reports one. With --junit FILE it
also writes one JUnit test case per tool, so `make test` counts lint with the tests.
"""
import argparse
import os
import subprocess
import sys
from xml.sax.saxutils import escape

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE_DIRS = ['src', 'tests', 'scripts', 'launch']
SKIP_DIRS = {'build', 'devel', '__pycache__', '.git'}
CPP_SUFFIXES = ('.cpp', '.cc', '.h', '.hpp')


def source_files(suffixes):
    found = []
    for top in SOURCE_DIRS:
        for folder, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs[:] = [d for d in dirs if d not in SKIP_DIRS]
            found += [os.path.join(folder, f) for f in files if f.endswith(suffixes)]
    return sorted(found)


def python_files():
    # Node executables may lack the .py suffix; their shebang gives them away.
    files = set(source_files(('.py',)))
    for path in source_files(('',)):
        if os.access(path, os.X_OK) and not path.endswith(CPP_SUFFIXES):
            with open(path, 'rb') as f:
                if b'python' in f.readline():
                    files.add(path)
    return sorted(files)


def run(cmd):
    proc = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    return proc.returncode, proc.stdout


def check_catkin_lint():
    code, out = run(['catkin_lint', '-W2', '--strict', '-q', 'src'])
    # rosdep's database needs the network; without it catkin_lint still checks the rest.
    lines = [ln for ln in out.splitlines()
             if 'rosdep' not in ln and 'unknown dependencies' not in ln]
    return code, '\n'.join(lines)


def check_flake8():
    files = python_files()
    return run(['flake8'] + files) if files else (0, '')


def check_clang_format():
    files = source_files(CPP_SUFFIXES)
    return run(['clang-format', '--dry-run', '--Werror'] + files) if files else (0, '')


CHECKS = [('catkin_lint', check_catkin_lint), ('flake8', check_flake8),
          ('clang_format', check_clang_format)]


def write_junit(path, results):
    failures = sum(1 for _, code, _ in results if code)
    cases = []
    for name, code, out in results:
        body = '<failure message="findings">%s</failure>' % escape(out) if code else ''
        cases.append('<testcase classname="lint" name="%s">%s</testcase>' % (name, body))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name="lint" tests="%d" '
                'failures="%d" errors="0">%s</testsuite>\n'
                % (len(results), failures, ''.join(cases)))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--junit', help='also write the results as JUnit XML to this file')
    args = parser.parse_args()
    results = []
    for name, check in CHECKS:
        code, out = check()
        status = 'FAILED' if code else 'ok'
        print('lint %-12s %s' % (name, status))
        if code and out.strip():
            print(out.rstrip())
        results.append((name, code, out))
    if args.junit:
        write_junit(args.junit, results)
    return 1 if any(code for _, code, _ in results) else 0


if __name__ == '__main__':
    sys.exit(main())
