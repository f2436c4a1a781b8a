#!/usr/bin/env bash
# Body of `make run`: trains one algorithm through the whole ROS stack (simulator +
# EKF + learner, lockstep, headless) and prints where the results are.
#   make run                      EKF-DQN(p=1), 150 episodes, seed 0
#   make run ALGO=dqn SEED=3 EPISODES=50 RUN=my_run RECORD=1
#   make run ALGO=paper/ekf_dqn_p1      the paper's literal configuration (its task: paper)
# An interrupted run (Ctrl-C) of the same name is resumed; a finished one is kept.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source catkin_ws/devel/setup.bash
set -u

algo="${ALGO:-ekf_dqn_p1}"
# The paper's configurations run on the paper's 0.1 s tick, every other one on the default.
default_task=default
[[ $algo == paper/* ]] && default_task=paper
task="${TASK:-$default_task}"
seed="${SEED:-0}"
episodes="${EPISODES:-0}"
run="${RUN:-${algo//\//_}_seed${seed}}"
record="${RECORD:-0}"
folder="runs/$run"

[ -f "config/learner/$algo.yaml" ] ||
  { echo "make run: no config/learner/$algo.yaml (ALGO is one of: $(cd config/learner && ls -- *.yaml paper/*.yaml | sed 's/\.yaml//' | tr '\n' ' '))" >&2; exit 2; }
[ -d "config/tasks/$task" ] ||
  { echo "make run: no config/tasks/$task/ (TASK is one of: $(ls config/tasks | tr '\n' ' '))" >&2; exit 2; }

resume=false
status=none
if [ -f "$folder/summary.json" ]; then
  status=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$folder/summary.json")
fi
if [ "$status" = completed ]; then
  echo "make run: $folder holds a finished run; pass RUN=<other name> or remove it" >&2
  exit 2
fi
# A run killed too hard to write its summary still has its periodic checkpoints.
if compgen -G "$folder/checkpoints/checkpoint_*.pt" >/dev/null; then
  echo "make run: resuming the unfinished run in $folder (status: $status)"
  resume=true
fi
mkdir -p "$folder"

code=0
roslaunch launch/navigation.launch algo:="$algo" task:="$task" seed:="$seed" episodes:="$episodes" \
  run_name:="$run" resume:="$resume" record:="$([ "$record" = 1 ] && echo true || echo false)" || code=$?

/usr/bin/python3 scripts/run_report.py "$folder" || code=1
exit $code
