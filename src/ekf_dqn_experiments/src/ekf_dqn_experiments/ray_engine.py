"""Sweeps on Ray: every (group, seed) of a spec is one Ray task that needs one CPU and runs
the run's ROS graph on whichever node it lands, with its own master port there, through the
same ros_graph.Slot and roslaunch command as the local pool, so a run is the same function
of its seed and config whichever engine runs it.

No file system is shared. The driver's run folders are held by a RunStore actor pinned to
the driver's node: a task fetches its run folder from it (empty for a new run, what reached
the driver for a retried or resumed one), trains in a folder of its own node, and sends the
files that changed back every time a new checkpoint appears, and once more at the end. A
worker killed mid-run therefore costs at most the episode it was in: the driver submits the
run again, and it resumes from the last checkpoint the driver holds. Ctrl-C on the driver
cancels every task; each stops its graph (the learner checkpoints) and sends that
checkpoint home first.

Ray is imported only here and only when this engine is used (`make deps-ray` installs it).
"""

import hashlib
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

from ekf_dqn_experiments import folder_sync, ros_graph
from ekf_dqn_experiments.sweep import DONE, Job
from ekf_dqn_learning.run_io import RunDirectory

SYNC_PERIOD = 0.2          # s between looks for a new checkpoint to send to the driver
MAX_RETRIES = 3            # times a run whose worker or node died is started again
CANCEL_GRACE = 90.0        # s the driver waits for cancelled tasks to send their checkpoints
TASK_FILE = 'ray_task.json'  # in a run folder: where and in which attempt the run last ran


class RunStore:
    """The driver's run folders, for tasks on any node (a Ray actor on the driver's node).
    Also the queue of what the tasks report (started where), for the driver's log."""

    def __init__(self, runs_root):
        self.runs_root = runs_root
        self.attempts = {}
        self.events = []

    def _folder(self, name):
        if not name or os.sep in name or name.startswith('.'):
            raise ValueError('not a run folder name: %r' % name)
        return os.path.join(self.runs_root, name)

    def fetch(self, name):
        """(attempt number, every file of the run folder) for a task starting on `name`."""
        self.attempts[name] = self.attempts.get(name, 0) + 1
        return self.attempts[name], folder_sync.read_folder(self._folder(name))

    def put(self, name, files, present):
        folder_sync.write_files(self._folder(name), files, present)
        return len(files)

    def note(self, line):
        self.events.append(line)

    def take_events(self):
        events, self.events = self.events, []
        return events


def pythonpath(root):
    """Where a worker imports this package (and the learner's) from: the workspace at the
    driver's path, which every node of a cluster started from the project's image has."""
    src = os.path.join(root, 'catkin_ws', 'src')
    return os.pathsep.join(os.path.join(src, package, 'src')
                           for package in ('ekf_dqn_experiments', 'ekf_dqn_learning'))


# BLAS threads change the order of the network's sums, so a run's losses (and, in time, its
# actions) depend on them. The learner runs one unless OPENBLAS_NUM_THREADS says otherwise
# (ekf_dqn_learning.blas_threads); a graph gets the driver's values, so that a driver that
# sets it sets it for every run, and OMP_NUM_THREADS, which Ray sets to 1 in its workers.
THREAD_VARIABLES = ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS')


def driver_threads():
    """The thread variables of the driver's environment (None: unset), for run_task."""
    return {name: os.environ.get(name) for name in THREAD_VARIABLES}


def workspace_env(root, threads):
    """The environment of a shell that sourced the workspace (a Ray worker is started by
    `ray start`, which need not have sourced it), with the driver's `threads` variables."""
    space = os.environ.get('CATKIN_SPACE', 'devel')
    setup = os.path.join(root, 'catkin_ws', space, 'setup.bash')
    if not os.path.isfile(setup):
        raise RuntimeError('%s has no %s: build the workspace on this node (make build)'
                           % (socket.gethostname(), setup))
    dump = subprocess.run(['bash', '-c', 'set +u; source "$0" >/dev/null && env -0', setup],
                          stdout=subprocess.PIPE, check=True, env=dict(
                              os.environ, PATH='/usr/bin:' + os.environ.get('PATH', ''))).stdout
    env = dict(item.split('=', 1) for item in dump.decode().split('\0') if '=' in item)
    for name, value in threads.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return env


def _send(store, name, mirror, previous=None):
    """Sends what changed; returns the reference of the newest send. Nothing waits for it
    here: a task blocked in ray.get gives its CPU back to Ray, which would start another
    graph on it. The store runs one caller's sends in order, and the driver waits for the
    last one before it reads the folder."""
    files, present = mirror.changes()
    return store.put.remote(name, files, present) if files else previous


def _work_folder(job):
    """A fresh node-local folder for this attempt; the folders of earlier attempts of the
    same run on this node (a worker killed there) are removed first."""
    key = hashlib.sha1(('%s %s' % (socket.gethostname(), job.run_dir)).encode()).hexdigest()[:12]
    parent = os.path.join(tempfile.gettempdir(), 'ekf_dqn_ray', key)
    shutil.rmtree(parent, ignore_errors=True)
    os.makedirs(parent)
    return tempfile.mkdtemp(dir=parent)


def run_task(job, spec, fetched, store, driver_root, threads, first_port):
    """The body of one Ray task: the rest of `job` (train, resume or evaluate) through a ROS
    graph on this node, starting from `fetched` = RunStore.fetch (a task argument, so Ray
    resolves it before the task takes its CPU). Returns {'code', 'node', 'attempt',
    'seconds', 'sent'}; 'sent' is the reference of the last send to the driver."""
    import ray
    # ray.cancel interrupts a task the way Ctrl-C does, which does nothing in a worker that
    # inherited SIGINT ignored (a Ray started from a background shell): restore it.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    start = time.monotonic()
    root = os.environ.get('EKF_DQN_ROOT', driver_root)
    node = ray.util.get_node_ip_address()
    attempt, files = fetched
    work = _work_folder(job)
    try:
        run_dir = os.path.join(work, job.name)
        os.makedirs(run_dir)
        folder_sync.write_files(run_dir, files)
        mirror = folder_sync.FolderMirror(run_dir, folder_sync.FolderMirror.signatures(run_dir))
        run = ros_graph.SweepRun(root, Job(job.group, job.seed, run_dir), spec)
        code, sent = 0, None
        if run.what != DONE:
            slot = ros_graph.Slot(run, first_port, root, workspace_env(root, threads))
            with open(os.path.join(run_dir, TASK_FILE), 'w') as stream:
                json.dump({'node': node, 'host': socket.gethostname(), 'pid': os.getpid(),
                           'attempt': attempt, 'todo': run.what, 'port': slot.port}, stream)
            sent = _send(store, job.name, mirror)
            store.note.remote('  start %s (%s) on %s port %d%s' % (
                job.name, run.what, node, slot.port,
                ', attempt %d' % attempt if attempt > 1 else ''))
            code, sent = _run_graph(slot, store, job.name, mirror, sent)
        sent = _send(store, job.name, mirror, sent)
    finally:
        shutil.rmtree(os.path.dirname(work), ignore_errors=True)
    return {'code': code, 'node': node, 'attempt': attempt,
            'seconds': time.monotonic() - start, 'sent': sent}


def _run_graph(slot, store, name, mirror, sent):
    """Runs the graph to its end, sending each new checkpoint home; on cancellation
    (KeyboardInterrupt from ray.cancel) stops it and sends its last checkpoint first.
    Returns (exit code, reference of the last send)."""
    import ray
    run_dir = slot.task.run_dir
    folder = RunDirectory(os.path.dirname(run_dir), os.path.basename(run_dir))
    newest_sent = folder.latest_checkpoint()
    try:
        slot.start()
        while slot.poll() is None:
            time.sleep(SYNC_PERIOD)
            newest = folder.latest_checkpoint()     # a new one is worth sending home
            if newest != newest_sent:
                sent = _send(store, name, mirror, sent)
                newest_sent = newest
        return slot.poll(), sent
    except KeyboardInterrupt:
        slot.stop()
        last = _send(store, name, mirror, sent)
        if last is not None:
            ray.get(last)       # the sweep is stopping: no other graph takes the CPU now
        raise
    finally:
        slot.stop()


def _is_lost_worker(ray, exc):
    """A failure of the machine, not of the run: the task is worth another attempt."""
    return isinstance(exc, ray.exceptions.RayError) and not isinstance(
        exc, (ray.exceptions.RayTaskError, ray.exceptions.TaskCancelledError))


def run_pool(tasks, title, root, on_finished, address=None, num_cpus=None,
             first_port=ros_graph.FIRST_PORT):
    """Runs the sweep tasks (scripts/experiments.py's SweepTask: job, spec, name, run_dir,
    what, left()) whose `what` is not DONE as Ray tasks; `on_finished(task, exit code,
    seconds)` is called in the driver as each ends. `address`: a running cluster's, or None
    for a Ray instance started here with `num_cpus` CPUs.

    Returns (exit code: 0, or 130 on Ctrl-C; runs started)."""
    if address and 'RAY_AUTH_MODE' not in os.environ and _auth_token_present():
        # `ray start` turns Ray's token authentication on, but a driver only sends the token
        # when told to, and reads that when Ray is first imported.
        os.environ['RAY_AUTH_MODE'] = 'token'
    import ray
    from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy
    pending = [t for t in tasks if t.what != DONE]
    if not pending:
        print('%s: %d runs, %d finished before, 0 to do' % (title, len(tasks), len(tasks)),
              flush=True)
        return 0, 0
    ray.init(address=address, num_cpus=num_cpus if address is None else None,
             include_dashboard=False, logging_level='WARNING',
             runtime_env={'env_vars': {'PYTHONPATH': pythonpath(root)}})
    # Ray's core worker puts a handler of its own on SIGTERM that ends the driver at once;
    # a sweep must stop its runs first, as on Ctrl-C.
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    code = 0
    try:
        here = ray.get_runtime_context().get_node_id()
        store = ray.remote(num_cpus=0)(RunStore).options(
            scheduling_strategy=NodeAffinitySchedulingStrategy(here, soft=False)).remote(
                os.path.dirname(pending[0].run_dir))
        # Retried here, not by Ray: a retry must start from what the driver holds now.
        remote = ray.remote(run_task).options(num_cpus=1, max_retries=0)
        cpus = int(ray.cluster_resources().get('CPU', 0))
        nodes = sum(1 for n in ray.nodes() if n.get('Alive'))
        print('%s: %d runs, %d finished before, %d to do, on Ray (%d CPUs on %d nodes)'
              % (title, len(tasks), len(tasks) - len(pending), len(pending), cpus, nodes),
              flush=True)

        def submit(task):
            return remote.remote(task.job, task.spec, store.fetch.remote(task.name), store,
                                 root, threads, first_port)

        threads = driver_threads()
        running = {submit(t): t for t in pending}
        attempts = {t.name: 1 for t in pending}
        try:
            while running:
                ready, _ = ray.wait(list(running), num_returns=1, timeout=SYNC_PERIOD)
                for line in ray.get(store.take_events.remote()):
                    print(line, flush=True)
                for ref in ready:
                    task = running.pop(ref)
                    try:
                        result = ray.get(ref)
                        if result['sent'] is not None:
                            ray.get(result['sent'])
                    except ray.exceptions.RayError as exc:
                        if _is_lost_worker(ray, exc) and attempts[task.name] <= MAX_RETRIES:
                            attempts[task.name] += 1
                            print('  %s: its worker was lost (%s); attempt %d resumes from '
                                  'the driver\'s copy' % (task.name, type(exc).__name__,
                                                          attempts[task.name]), flush=True)
                            running[submit(task)] = task
                            continue
                        print('  %s: the Ray task failed: %s' % (task.name, exc), flush=True)
                        result = {'code': None, 'seconds': 0.0}
                    on_finished(task, result['code'], result['seconds'])
        except KeyboardInterrupt:
            code = 130
            print('interrupted: cancelling %d runs (each sends its checkpoint home; rerun to '
                  'resume)' % len(running), flush=True)
            _cancel(ray, list(running))
    finally:
        ray.shutdown()
        signal.signal(signal.SIGTERM, previous)
    return code, len(pending)


def _auth_token_present():
    return bool(os.environ.get('RAY_AUTH_TOKEN')) or os.path.isfile(os.environ.get(
        'RAY_AUTH_TOKEN_PATH', os.path.expanduser(os.path.join('~', '.ray', 'auth_token'))))


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt()


def _cancel(ray, refs):
    # A second Ctrl-C (or a SIGTERM) must not cut the tasks' last sends short.
    previous = {sig: signal.signal(sig, signal.SIG_IGN)
                for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        for ref in refs:
            ray.cancel(ref)
        ray.wait(refs, num_returns=len(refs), timeout=CANCEL_GRACE)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
