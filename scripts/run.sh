#!/usr/bin/env bash
# Body of `make run`: trains one algorithm through the whole ROS stack (simulator +
# EKF + learner, lockstep, headless) and prints where the results are.
#   make run                      EKF-DQN(p=1), 150 episodes, seed 0
#   make run ALGO=dqn SEED=3 EPISODES=50 RUN=my_run RECORD=1
#   make run ALGO=paper/ekf_dqn_p1      the paper's literal configuration (its task: paper)
#   make run OVERWRITE=1          start the run folder afresh, deleting what it holds
# An interrupted or killed run of the same name is resumed from its last checkpoint; a
# finished one is kept. Exit codes: 0 only when the learner finished cleanly (plain
# roslaunch exits 0 when a required node fails: scripts/roslaunch_checked.py reads how each
# node ended), 130 after Ctrl-C, 2 when a variable or the run folder is refused before
# anything starts (nothing is written then), else 1 with the failed node's error as the
# last lines. `make run` itself exits 2 whenever this script exits non-zero (make's own
# status for a failed recipe; its last line, "make: *** [Makefile:NN: run] Error C", names
# this script's code C); see README.md.
# RUNS_ROOT (default runs) and WORLD (a world file) are read from the environment.
set -euo pipefail
# shellcheck source=scripts/ros_env.sh
source "$(dirname "$0")/ros_env.sh"

algo="${ALGO:-ekf_dqn_p1}"
# The paper's configurations run on the paper's 0.1 s tick, every other one on the default.
default_task=default
[[ $algo == paper/* ]] && default_task=paper
task="${TASK:-$default_task}"
seed="${SEED:-0}"
episodes="${EPISODES:-}"
run="${RUN:-${algo//\//_}_seed${seed}}"
record="${RECORD:-0}"
overwrite="${OVERWRITE:-0}"
runs_root="${RUNS_ROOT:-runs}"
folder="$runs_root/$run"

# Named here: past this point a bad value would be blamed on the learner's config file.
[[ $seed =~ ^[0-9]+$ ]] || { echo "make run: SEED must be a whole number >= 0, got '$seed'" >&2; exit 2; }
# EPISODES=0 would read as "unset" downstream (the learner's ~episodes 0 = the config's).
[[ -z $episodes || $episodes =~ ^[1-9][0-9]*$ ]] ||
  { echo "make run: EPISODES must be a whole number >= 1 (empty: the config's run.episodes), got '$episodes'" >&2; exit 2; }
[[ $record =~ ^[01]$ ]] || { echo "make run: RECORD must be 0 or 1, got '$record'" >&2; exit 2; }
[[ $overwrite =~ ^[01]$ ]] || { echo "make run: OVERWRITE must be 0 or 1, got '$overwrite'" >&2; exit 2; }
# RUN names a folder of RUNS_ROOT, never a path: checked before launch.log or any folder is
# written (the learner refuses it too, but only once the graph is up).
[[ -n $run && $run != */* && $run != . && $run != .. ]] ||
  { echo "make run: RUN must be a folder name (no '/', not '.' or '..'; RUNS_ROOT picks the parent), got '$run'" >&2; exit 2; }
world_arg=()
if [ -n "${WORLD:-}" ]; then
  [ -f "$WORLD" ] || { echo "make run: WORLD: no file $WORLD" >&2; exit 2; }
  world_arg=(world:="$(realpath "$WORLD")")
fi

[ -f "config/learner/$algo.yaml" ] ||
  { echo "make run: no config/learner/$algo.yaml (ALGO is one of: $(cd config/learner && ls -- *.yaml paper/*.yaml | sed 's/\.yaml//' | tr '\n' ' '))" >&2; exit 2; }
[ -d "config/tasks/$task" ] ||
  { echo "make run: no config/tasks/$task/ (TASK is one of: $(ls config/tasks | tr '\n' ' '))" >&2; exit 2; }

resume=false
status=none
if [ -f "$folder/summary.json" ]; then
  status=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$folder/summary.json")
fi
if [ "$overwrite" = 1 ]; then
  [ -d "$folder" ] && echo "make run: OVERWRITE=1: starting $folder afresh (its episodes and checkpoints are deleted)"
elif [ "$status" = completed ]; then
  echo "make run: $folder holds a finished run; pass RUN=<other name>, OVERWRITE=1, or remove it" >&2
  exit 2
# A run killed too hard to write its summary still has its checkpoints (one per episode).
elif compgen -G "$folder/checkpoints/checkpoint_*.pt" >/dev/null; then
  echo "make run: resuming the unfinished run in $folder (status: $status)"
  resume=true
fi
mkdir -p "$folder"

explanation=$(mktemp)
trap 'rm -f "$explanation"' EXIT
code=0
/usr/bin/python3 scripts/roslaunch_checked.py --log "$folder/launch.log" --explanation "$explanation" -- \
  launch/navigation.launch algo:="$algo" task:="$task" seed:="$seed" episodes:="${episodes:-0}" \
  runs_root:="$(realpath "$runs_root")" run_name:="$run" resume:="$resume" \
  overwrite:="$([ "$overwrite" = 1 ] && echo true || echo false)" \
  record:="$([ "$record" = 1 ] && echo true || echo false)" "${world_arg[@]}" || code=$?

/usr/bin/python3 scripts/run_report.py "$folder" || { [ $code -ne 0 ] || code=1; }
# The failed node's own error is what a user must see last, after the report.
[ -s "$explanation" ] && cat "$explanation" >&2
exit $code
