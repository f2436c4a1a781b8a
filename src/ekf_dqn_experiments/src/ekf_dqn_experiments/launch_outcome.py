"""How a roslaunch run ended, read from what roslaunch prints (ROS-free).

roslaunch exits 0 whenever it shuts itself down, also when a required node died with exit
code 1 (a bad world file, a bad config): the outcome is only in its console output. ROS 1's
roslaunch (pmon.py, nodeprocess.py) writes, for a required node,

    ====...====REQUIRED process [learner-4] has died!
    process has finished cleanly | process has died [pid 12, exit code 1, cmd ...].
    log file: /.../learner-4*.log
    Initiating shutdown!
    ====...====

and `[name] process has died [...]` for a node that is not required. LaunchWatcher reads
those lines as they stream by: it tells what to show (a required learner that finished
cleanly is the normal end of a run, so its red banner becomes one plain line), the exit code
of the whole launch, and the failed node's own error lines to repeat at the very end.
Paths in what it shows are normalised (`/repo/launch/../config/x.yaml` ->
`/repo/config/x.yaml`, as launch files build them from `$(dirname)`), and a
`KeyboardInterrupt` (a node stopped by roslaunch's shutdown) is never taken for the error.
"""

import os
import re

ANSI = re.compile(r'\x1b\[[0-9;]*m')
REQUIRED = re.compile(r'REQUIRED process \[([^\]]+)\] has died!')
DIED = re.compile(r'process has died \[pid \d+, exit code (-?\d+)')
NOT_REQUIRED = re.compile(r'^\[([^\]]+)\] process has (died|finished cleanly)')
# rosconsole / rospy messages, and roslaunch's own errors (a bad launch argument).
ERROR = re.compile(r'\[(ERROR|FATAL)\]|^(RLException|ERROR):')
TRACEBACK = 'Traceback (most recent call last):'
# roslaunch could not start a node (its package or executable is missing) and runs on without
# it: the launch can never end by itself.
CANNOT_LAUNCH = re.compile(r'cannot launch node of type \[([^\]]+)\]')
LAUNCH_START = '... logging to '  # roslaunch's first line

# An absolute path with a `.` or `..` component.
DOTTED_PATH = re.compile(r'(?<![\w.~:/])/[^\s\'"(),;:\[\]]*/\.\.?(?=/)[^\s\'"(),;:\[\]]*')
# A Python node interrupted by roslaunch's SIGINT: a consequence of the shutdown, not a cause.
INTERRUPT = 'KeyboardInterrupt'

OK, FAILED, INTERRUPTED = 0, 1, 130
ERROR_LINES = 8  # a node's fatal message plus the few errors before it


def plain(line):
    return ANSI.sub('', line).rstrip('\n')


def normalise_paths(text):
    """`text` with every absolute path that has `.` / `..` components normalised."""
    return DOTTED_PATH.sub(lambda m: os.path.normpath(m.group(0)), text)


def exit_code_of(description):
    """The exit code in an exit description: 0 clean, None when roslaunch gives none."""
    if 'finished cleanly' in description:
        return 0
    match = DIED.search(description)
    return int(match.group(1)) if match else None


class LaunchWatcher:
    """Feed it roslaunch's output line by line; `main_node` is the node whose clean exit is
    the launch's normal end (its roslaunch name is `main_node-N`)."""

    def __init__(self, main_node='learner'):
        self.main_node = main_node
        self._reset()

    def _reset(self):
        self.required = None       # (name, exit code) of the first required node that died
        self.other_failures = []   # (name, exit code) of other nodes that died with code != 0
        self.errors = []           # error lines before the first required death
        self._banner = None
        self._traceback = False
        self.unlaunchable = None   # the node type roslaunch could not start

    def feed(self, line):
        """The lines to show for `line` (none while a banner is buffered)."""
        line = normalise_paths(line)
        text = plain(line)
        if self._banner is not None:
            self._banner.append(line)
            if text.startswith('=' * 20) or len(self._banner) > 6:
                return self._close_banner()
            return []
        if text.startswith(LAUNCH_START):
            # A log appended to by several attempts: only the last one counts.
            self._reset()
        match = REQUIRED.search(text)
        if match:
            self._banner = [line]
            self._banner_name = match.group(1)
            return []
        self._note(text)
        return [line]

    @property
    def should_stop(self):
        """True once the launch cannot succeed any more but roslaunch would run on."""
        return self.unlaunchable is not None

    def finish(self):
        """Lines still buffered when the output ends."""
        return self._close_banner() if self._banner is not None else []

    def _note(self, text):
        match = NOT_REQUIRED.search(text)
        if match and self.required is None:
            code = exit_code_of(text)
            if code != 0:
                self.other_failures.append((match.group(1), code))
        if self.required is not None:
            return  # what nodes print while being shut down is not why the launch ended
        unlaunchable = CANNOT_LAUNCH.search(text)
        if unlaunchable and self.unlaunchable is None:
            self.unlaunchable = unlaunchable.group(1)
        if text.startswith(TRACEBACK):
            self._traceback = True
        elif self._traceback and text and not text.startswith(' '):
            # The exception line ends a Python traceback.
            self._traceback = False
            if not text.startswith(INTERRUPT):
                self._add_error(text)
        elif ERROR.search(text) or match and exit_code_of(text) != 0:
            self._add_error(text)

    def _add_error(self, text):
        self.errors = (self.errors + [text])[-ERROR_LINES:]

    def _close_banner(self):
        banner, self._banner = self._banner, None
        description = '\n'.join(plain(line) for line in banner[1:])
        code = exit_code_of(description)
        name = self._banner_name
        if self.required is None:
            self.required = (name, code)
        if code == 0 and self.is_main(name):
            return ['[%s] finished: stopping the other nodes\n' % name]
        return banner

    def is_main(self, name):
        return name.rsplit('-', 1)[0] == self.main_node

    def exit_code(self, roslaunch_code=0, interrupted=False):
        """0 when the main node ended cleanly and nothing else failed, 130 when stopped by
        Ctrl-C / SIGTERM, 1 for any node failure (roslaunch's own code when it failed)."""
        if self.unlaunchable is not None:
            return FAILED  # stopped because of it, whatever roslaunch's code then
        if interrupted:
            return INTERRUPTED
        if roslaunch_code:
            return roslaunch_code
        if self.required is None:
            # roslaunch ended without a required node ending it: nothing says it worked.
            return FAILED
        name, code = self.required
        if self.is_main(name) and code == INTERRUPTED and not self.other_failures:
            return INTERRUPTED
        if self.is_main(name) and code == 0 and not self.other_failures:
            return OK
        return FAILED

    def explanation(self, roslaunch_code=0, interrupted=False):
        """Why the launch failed, ending with the failed node's own error lines ([] if it
        did not fail)."""
        if self.exit_code(roslaunch_code, interrupted) in (OK, INTERRUPTED):
            return []
        if self.unlaunchable is not None:
            lines = ['roslaunch could not start a node of type %s (stopped the launch)'
                     % self.unlaunchable]
        elif roslaunch_code:
            lines = ['roslaunch itself failed (exit code %d)' % roslaunch_code]
        elif self.required is None:
            lines = ['roslaunch ended without its required nodes ending it']
        else:
            name, code = self.required
            lines = ['required node %s %s' % (name, 'ended although it should run to the end'
                                              if code == 0 else 'exited with code %s' % code)]
        lines += ['node %s exited with code %s' % failure for failure in self.other_failures]
        if self.errors:
            lines.append('its last error messages:')
            lines += ['  ' + line for line in self._failed_node_last(self.errors)]
        return lines

    def _failed_node_last(self, errors):
        """The errors, the failed required node's own ones last (its messages start with
        its name: "simulator: ..."), so the one real error is the very last line."""
        if self.unlaunchable is not None:
            return [e for e in errors if not CANNOT_LAUNCH.search(e)] + [
                e for e in errors if CANNOT_LAUNCH.search(e)]
        if self.required is None:
            return errors
        node = self.required[0].rsplit('-', 1)[0]
        own = re.compile(r'(\]: |^)/?%s: ' % re.escape(node))
        return [e for e in errors if not own.search(e)] + [e for e in errors if own.search(e)]


def explain_log(path, main_node='learner'):
    """LaunchWatcher.explanation() of a saved console log ([] when it shows no failure)."""
    watcher = LaunchWatcher(main_node)
    try:
        with open(path, errors='replace') as stream:
            for line in stream:
                watcher.feed(line)
    except FileNotFoundError:
        return []
    watcher.finish()
    return watcher.explanation()
