#!/usr/bin/env python3
"""Sums every JUnit XML file under a results folder into `N passed, N failed[, N skipped]`.

rostest writes two files per test node: rosunit-<test-name>.xml with the node's own cases
and a rostest-*.xml wrapper with one case, `test<test-name>`, for the node as a whole.
A wrapper case is counted only when it failed without a failing case of its own node
behind it (a crash, a time-out, a missing result), so nothing is counted twice.
Exits non-zero if anything failed or no test ran at all.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        return [('unreadable result %s' % path, 'failed', str(exc))]
    found = []
    for case in root.iter('testcase'):
        if case.find('failure') is not None or case.find('error') is not None:
            verdict = 'failed'
        elif case.find('skipped') is not None:
            verdict = 'skipped'
        else:
            verdict = 'passed'
        found.append(('%s.%s' % (case.get('classname'), case.get('name')), verdict, path))
    suite_errors = int(root.get('errors', 0) or 0) + int(root.get('failures', 0) or 0)
    if not found and suite_errors:
        found.append(('%s (suite)' % path, 'failed', path))
    return found


def node_failed_itself(wrapper_case, by_base):
    """True if the rosunit file behind a rostest wrapper case holds a failure of its own."""
    test_name = wrapper_case.rsplit('.', 1)[-1][len('test'):]
    own = by_base.get('rosunit-%s.xml' % test_name)
    return own is not None and any(v == 'failed' for _, v, _ in cases(own))


def summarise(folder):
    counts = {'passed': 0, 'failed': 0, 'skipped': 0}
    failed_names = []
    files = sorted(glob.glob(os.path.join(folder, '**', '*.xml'), recursive=True))
    by_base = {os.path.basename(f): f for f in files}
    for path in files:
        base = os.path.basename(path)
        results = cases(path)
        if base.startswith('rostest-'):
            results = [r for r in results
                       if r[1] == 'failed' and not node_failed_itself(r[0], by_base)]
        for name, verdict, _ in results:
            counts[verdict] += 1
            if verdict == 'failed':
                failed_names.append(name)
    return counts, failed_names


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else 'catkin_ws/build/test_results'
    counts, failed_names = summarise(folder)
    for name in failed_names:
        print('FAILED: %s' % name)
    line = '%d passed, %d failed' % (counts['passed'], counts['failed'])
    if counts['skipped']:
        line += ', %d skipped' % counts['skipped']
    print(line)
    ran = counts['passed'] + counts['failed']
    return 1 if counts['failed'] or ran == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
