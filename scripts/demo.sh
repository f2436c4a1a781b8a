#!/usr/bin/env bash
# Body of `make demo`: a trained policy drives the people track in real time (simulator
# realtime mode, EKF, safety node on; the learner greedy: no exploration, no learning),
# records runs/<RUN>/run.bag and writes the run report (runs/<RUN>/report/index.html) at the
# end, also after Ctrl-C.
#   make demo                         the committed policy, 120 sim s, headless
#   make demo RVIZ=1                  with rviz (config/rviz/demo.rviz; needs rviz, a display)
#   make demo DURATION=0              until Ctrl-C
#   make demo POLICY=runs/NAME/checkpoints/selected.pt RUN=mine SEED=3 RTF=2
# Variables (environment): RUN (folder of RUNS_ROOT, default demo; an earlier demo there is
# replaced, a training run is refused), DURATION (sim s after which no new episode starts;
# the episode then running ends first; 0: until Ctrl-C; default 120), POLICY (a policy file
# or a run's checkpoint; default src/ekf_dqn_learning/models/demo_policy.pt), SEED (of the
# demo's episodes, default 0), RTF (sim s per wall s, default 1), RVIZ (0/1), WORLD (default
# config/worlds/track_people.yaml), RUNS_ROOT (default runs).
# Exit codes: 0 when the demo ended (by DURATION or Ctrl-C / SIGTERM) with its bag closed and
# its report written; 1 when a node failed or the report could not be written; 2 when a
# variable is refused (nothing is started or written then).
set -euo pipefail
# shellcheck source=scripts/ros_env.sh
source "$(dirname "$0")/ros_env.sh"

run="${RUN:-demo}"
duration="${DURATION:-120}"
policy="${POLICY:-src/ekf_dqn_learning/models/demo_policy.pt}"
seed="${SEED:-0}"
rtf="${RTF:-1}"
rviz="${RVIZ:-0}"
world="${WORLD:-config/worlds/track_people.yaml}"
runs_root="${RUNS_ROOT:-runs}"
folder="$runs_root/$run"

refuse() { echo "make demo: $*" >&2; exit 2; }
[[ -n $run && $run != */* && $run != . && $run != .. ]] ||
  refuse "RUN must be a folder name (no '/', not '.' or '..'; RUNS_ROOT picks the parent), got '$run'"
[[ $duration =~ ^[0-9]+([.][0-9]+)?$ ]] ||
  refuse "DURATION must be a number of sim seconds >= 0 (0: until Ctrl-C), got '$duration'"
[[ $seed =~ ^[0-9]+$ ]] || refuse "SEED must be a whole number >= 0, got '$seed'"
[[ $rtf =~ ^[0-9]+([.][0-9]+)?$ ]] && awk "BEGIN{exit !($rtf > 0)}" ||
  refuse "RTF must be a number > 0 (sim seconds per wall second), got '$rtf'"
[[ $rviz =~ ^[01]$ ]] || refuse "RVIZ must be 0 or 1, got '$rviz'"
[ -f "$policy" ] || refuse "POLICY: no file $policy (a policy file, or a run's checkpoints/selected.pt or final.pt)"
[ -f "$world" ] || refuse "WORLD: no file $world"
if [ "$rviz" = 1 ]; then
  command -v rviz >/dev/null ||
    refuse "RVIZ=1 but rviz is not installed (apt-get install rviz); it is optional: run without RVIZ and watch with 'rviz -d config/rviz/demo.rviz' if you install it later"
  [ -n "${DISPLAY:-}" ] || refuse "RVIZ=1 needs a display (DISPLAY is not set)"
fi
# A demo folder is replaced; a training run's never (its checkpoints may be the policy).
if [ -f "$folder/episodes.csv" ] || compgen -G "$folder/checkpoints/*.pt" >/dev/null; then
  mode=$(/usr/bin/python3 -c 'import json,sys
try: print(json.load(open(sys.argv[1])).get("mode", ""))
except (OSError, ValueError): print("")' "$folder/summary.json")
  [ "$mode" = demo ] || refuse "$folder holds a training run, not a demo: pick another RUN"
fi
mkdir -p "$folder"
rm -rf "$folder/report" "$folder/run.bag" "$folder/run.bag.active"

echo "make demo: policy $policy, world $world, $([ "$duration" = 0 ] && echo 'until Ctrl-C' ||
  echo "$duration sim s") at ${rtf}x real time, seed $seed -> $folder"
[ "$rviz" = 1 ] || echo "make demo: headless; to watch, in another shell: ROS_MASTER_URI=${ROS_MASTER_URI:-http://localhost:11311} rviz -d config/rviz/demo.rviz"
started=$(date +%s.%N)
code=0
/usr/bin/python3 scripts/roslaunch_checked.py --log "$folder/launch.log" -- \
  launch/demo.launch policy:="$(realpath "$policy")" world:="$(realpath "$world")" \
  duration:="$duration" seed:="$seed" real_time_factor:="$rtf" run_name:="$run" \
  runs_root:="$(realpath "$runs_root")" rviz:="$([ "$rviz" = 1 ] && echo true || echo false)" ||
  code=$?
wall=$(awk "BEGIN{printf \"%.1f\", $(date +%s.%N) - $started}")

# The report is written even after Ctrl-C; a second Ctrl-C must not cut it.
trap '' INT
bag="$folder/run.bag"
[ -f "$bag" ] || { [ -f "$bag.active" ] && bag="$bag.active"; }
report=0
if [ -f "$bag" ]; then
  /usr/bin/python3 scripts/run_report_bag.py "$bag" || report=$?
else
  echo "make demo: no bag in $folder (the recorder never started)" >&2
  report=1
fi
/usr/bin/python3 - "$folder" "$wall" <<'PY' || true
import json, sys
folder, wall = sys.argv[1], sys.argv[2]
try:
    s = json.load(open(folder + '/summary.json'))
except (OSError, ValueError):
    sys.exit('make demo: %s has no summary.json' % folder)
env = s.get('env') or {}
print('demo:            %s (%s)' % (folder, s.get('status')))
print('episodes:        %d finished, %d successes, %d person contacts, %d collisions, '
      '%d timeouts' % (s['episodes'], s['successes'], s['person_hits'], s['collisions'],
                       s['timeouts']))
print('driven:          %.1f sim s in %s wall s (launch to exit); safety node changed %d '
      'commands' % (s.get('sim_s_driven') or 0.0, wall, s['safety_braked_ticks']))
if env:
    print('realtime:        %d of %d commands came after their tick (applied a tick late)'
          % (env.get('commands_late', 0), env.get('commands_sent', 0)))
PY
[ -f "$folder/report/index.html" ] && echo "report:          $(realpath "$folder/report/index.html")"
# Ctrl-C / SIGTERM (130) is how a demo without DURATION ends: not a failure.
if [ $code -ne 0 ] && [ $code -ne 130 ]; then exit 1; fi
[ $report -eq 0 ] || exit 1
exit 0
