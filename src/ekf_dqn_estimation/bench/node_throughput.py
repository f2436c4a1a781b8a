#!/usr/bin/python3
"""Throughput, CPU and latency of ekf_node in event mode, fed by a C++ sender (bench_sender).

Own ROS master on --port. For each run ekf_node is started fresh with config/ekf.yaml,
datum.yaml and robot.yaml (wall time), and bench_sender publishes IMU (in a sideways
imu_link, so the tf path is exercised), wheel odometry and GPS at a paced rate:
- ceiling: rising rates; the node's ceiling is the highest rate with none dropped
  (received == sent by ekf_node's own counters);
- real rate (--real-rate msgs/s, a robot's IMU + odometry + GPS): the node's CPU share;
- latency: message stamp (wall time at sending) to the ekf/odom it produced, at a moderate
  rate with event/reorder_window 0 (the window adds its own length by design).
Prints one table; exits non-zero if the ceiling is below --min-rate.
"""
import argparse
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
CONFIG = os.path.normpath(os.path.join(HERE, '..', '..', '..', 'config'))
DATUM = (40.4168, -3.7038, 650.0)


def cpu_seconds(pid):
    with open('/proc/%d/stat' % pid) as stream:
        fields = stream.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def run(env, rate, count, extra=()):
    """One fresh ekf_node, one sender run: (sender's figures, node CPU share)."""
    for name in ('ekf.yaml', 'datum.yaml', 'robot.yaml'):
        subprocess.run(['rosparam', 'load', os.path.join(CONFIG, name), '/ekf_node'], env=env,
                       check=True)
    params = [('mode', 'event'), ('diagnostics_period', '0.05')] + list(extra)
    for key, value in params:
        subprocess.run(['rosparam', 'set', '/ekf_node/' + key, value], env=env, check=True)
    node = subprocess.Popen(['rosrun', 'ekf_dqn_estimation', 'ekf_node'], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.0)
        cpu0, wall0 = cpu_seconds(node.pid), time.monotonic()
        out = subprocess.run(['rosrun', 'ekf_dqn_estimation', 'ekf_bench_sender', str(rate),
                              str(count)] + [str(v) for v in DATUM], env=env,
                             stdout=subprocess.PIPE, universal_newlines=True, timeout=120)
        cpu = (cpu_seconds(node.pid) - cpu0) / (time.monotonic() - wall0)
        words = out.stdout.split()
        figures = {words[i]: float(words[i + 1]) for i in range(0, len(words) - 1, 2)}
        return figures, cpu
    finally:
        node.terminate()
        node.wait()
        subprocess.run(['rosparam', 'delete', '/ekf_node'], env=env,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--port', type=int, default=11399)
    parser.add_argument('--rates', default='10000,20000,25000,30000', help='msgs/s, ceiling')
    parser.add_argument('--seconds', type=float, default=2.0, help='per ceiling run')
    parser.add_argument('--real-rate', type=float, default=50.0,
                        help='msgs/s of a robot (IMU + odometry + GPS), for the CPU share')
    parser.add_argument('--min-rate', type=float, default=20000.0, help='pass threshold')
    args = parser.parse_args()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % args.port)
    core = subprocess.Popen(['roscore', '-p', str(args.port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = []
    try:
        time.sleep(2.0)
        ceiling = 0.0
        for rate in [float(r) for r in args.rates.split(',')]:
            f, cpu = run(env, rate, int(rate * args.seconds))
            dropped = int(f['sent'] - f['received'])
            rows.append(('ceiling', rate, f, cpu, dropped))
            if dropped == 0 and f['sent'] / f['send_s'] >= 0.98 * rate:
                ceiling = max(ceiling, rate)
        f, cpu = run(env, args.real_rate, int(args.real_rate * 10))
        rows.append(('real rate', args.real_rate, f, cpu, int(f['sent'] - f['received'])))
        f, cpu = run(env, 1000.0, 5000, [('event/reorder_window', '0.0')])
        rows.append(('latency, window 0', 1000.0, f, cpu, int(f['sent'] - f['received'])))
    finally:
        core.terminate()
        core.wait()
    print('| run | target msgs/s | sent | received | dropped | processed msgs/s | node CPU | '
          'latency median / p99 (ms) |')
    print('|---|---|---|---|---|---|---|---|')
    for name, rate, f, cpu, dropped in rows:
        print('| %s | %.0f | %d | %d | %d | %.0f | %.1f %% | %.3f / %.3f |' % (
            name, rate, f['sent'], f['received'], dropped, f['received'] / f['done_s'],
            100 * cpu, f['latency_median_us'] / 1e3, f['latency_p99_us'] / 1e3))
    ok = ceiling >= args.min_rate
    print('node ceiling (none dropped): %.0f msgs/s (target >= %.0f): %s'
          % (ceiling, args.min_rate, 'PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
