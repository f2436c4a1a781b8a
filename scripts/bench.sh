#!/usr/bin/env bash
# Body of `make bench`: every benchmark, each printing its own table. Targets are the
# issues'; a benchmark never fails `make test`, only this command.
#   make bench                    all of them, the 150-episode training run included
#   BENCH_EPISODES=20 make bench  a shorter training run
set -euo pipefail
# shellcheck source=scripts/ros_env.sh
source "$(dirname "$0")/ros_env.sh"
lib=catkin_ws/devel/lib
out=$(mktemp -d)
status=0

section() { printf '\n== %s\n' "$1"; }

section "simulator core (target >= 10000 ticks/s without camera, >= 400 with 80x60 camera)"
"$lib/ekf_dqn_sim/sim_bench" config/worlds/track.yaml 20000 4000 | tee "$out/sim.txt" || status=1

section "simulator core with people, camera off (targets: >= 10000 ticks/s with the crowd scenario's 8 social walkers, >= 1000 with 100 people)"
crowd=$(/usr/bin/python3 scripts/safety_suite.py --worlds-only | grep '/crowd.yaml$')
"$lib/ekf_dqn_sim/sim_bench" "$crowd" 20000 1 | grep -v "core + camera" || status=1
"$lib/ekf_dqn_sim/sim_bench" --people 100 config/worlds/track.yaml 2000 || status=1

section "simulator through ROS, lockstep with a C++ echo (target >= 1000 ticks/s), ping-pong, peak RSS"
/usr/bin/python3 src/ekf_dqn_sim/bench/lockstep_bench.py --ticks 5000 || status=1

section "EKF core (targets: predict + update <= 10 us, P = 2 prediction <= 5 us)"
"$lib/ekf_dqn_estimation/ekf_bench" | tee "$out/ekf.txt" || status=1

section "EKF node, event mode, C++ sender: ceiling with none dropped (target >= 20000 msgs/s), CPU at a robot's rate, median latency stamp -> ekf/odom (target <= 1 ms)"
/usr/bin/python3 src/ekf_dqn_estimation/bench/node_throughput.py || status=1

section "safety classifier, column locator and the small classifier, cv::dnn per frame (target <= 5 ms median each)"
"$lib/ekf_dqn_safety/safety_bench" src/ekf_dqn_safety/models/person_near.yaml config/sensors.yaml \
  300 src/ekf_dqn_safety/models/person_columns.yaml || status=1
"$lib/ekf_dqn_safety/safety_bench" src/ekf_dqn_safety/models/person_near_small/person_near.yaml \
  config/sensors.yaml 300 || status=1

section "real-camera person detectors, whole locate() per frame on the annotated photos (target <= 5 ms median each)"
"$lib/ekf_dqn_safety/person_bench" src/ekf_dqn_safety/test/fixtures/people_frames.yaml \
  src/ekf_dqn_safety/models 3 300 160 || status=1

section "safety node latency, frame + command to gated command (target <= 10 ms), stack ticks/s, per backend"
/usr/bin/python3 src/ekf_dqn_safety/bench/node_latency.py || status=1

section "learner step without ROS (act + observe, one batch-64 update)"
(cd src/ekf_dqn_learning/src && /usr/bin/python3 -m ekf_dqn_learning.bench &&
  /usr/bin/python3 -m ekf_dqn_learning.bench --config ../../../config/learner/ekf_dqn_p1.yaml) ||
  status=1

section "the learner's update as it runs vs the same ops in TorchScript (what a learner without Python would gain)"
/usr/bin/python3 scripts/bench_update_torchscript.py || status=1

section "the same learner step pinned to one CPU, the other idle vs spinning (how much the two CPUs share)"
/usr/bin/python3 scripts/bench_cpu_sharing.py || status=1

episodes="${BENCH_EPISODES:-150}"
section "training run through the full ROS stack, EKF-DQN(p=1), $episodes episodes (target <= 180 s for 150)"
/usr/bin/python3 scripts/bench_training.py --episodes "$episodes" || status=1

safety_episodes="${BENCH_SAFETY_EPISODES:-20}"
section "training run with the safety node in the loop, people track, $safety_episodes episodes, the classifier then the small one (target >= 250 steps/s)"
/usr/bin/python3 scripts/bench_training.py --episodes "$safety_episodes" --safety \
  --safety-model src/ekf_dqn_safety/models/person_near.yaml || status=1
/usr/bin/python3 scripts/bench_training.py --episodes "$safety_episodes" --safety \
  --safety-model src/ekf_dqn_safety/models/person_near_small/person_near.yaml || status=1

section "experiment sweep: 1 vs N ROS graphs at a time, local engine vs Ray (make reproduce: target <= 30 min)"
/usr/bin/python3 scripts/bench_sweep.py || status=1

rm -rf "$out"
exit $status
