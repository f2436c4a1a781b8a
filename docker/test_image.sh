#!/usr/bin/env bash
# Body of `make docker-test`: trains EPISODES (default 3) episodes inside the image $IMAGE
# (default ekf-dqn) with `make run`, and checks that runs/docker_test/episodes.csv has one
# row per episode. Through `docker run` / `podman run` where the engine can start a
# container; where it cannot (podman here: "the container runtime may not set resource
# limits"), through the image's own file system: `podman mount` of a container made from
# it, /proc, /dev, /sys, /etc/hosts and /etc/resolv.conf bound in, the image's environment
# and working directory, and chroot. ROUTE=run or ROUTE=chroot forces one. TIMEOUT (seconds,
# default 1800) bounds the command.
#   make docker-test                        3 episodes
#   make docker-test EPISODES=10
#   ROUTE=chroot CMD='make run ALGO=dqn EPISODES=1' docker/test_image.sh   any command
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=docker/engine.sh
source docker/engine.sh

image="${IMAGE:-ekf-dqn}"
episodes="${EPISODES:-3}"
route="${ROUTE:-auto}"
[[ $episodes =~ ^[1-9][0-9]*$ ]] || { echo "make docker-test: EPISODES must be >= 1, got '$episodes'" >&2; exit 2; }
case "$route" in
  auto | run | chroot) ;;
  *) echo "make docker-test: ROUTE must be auto, run or chroot, got '$route'" >&2; exit 2 ;;
esac
cmd="${CMD:-make run EPISODES=$episodes RUN=docker_test OVERWRITE=1}"
# A hung command (e.g. roslaunch waiting on a node that never started) fails the test.
limit="${TIMEOUT:-1800}"
[[ $limit =~ ^[1-9][0-9]*$ ]] || { echo "make docker-test: TIMEOUT must be seconds >= 1, got '$limit'" >&2; exit 2; }
engine_pick
"$engine" image inspect "$image" >/dev/null 2>&1 ||
  { echo "make docker-test: no image $image ($engine): make docker first" >&2; exit 2; }

# The runs folder lives on the host, as with -v "$PWD/runs:/ekf-dqn/runs".
runs="$(mktemp -d /var/tmp/ekf-dqn-docker-test.XXXXXX)"
chmod 755 "$runs"
ctr=""
mnt=""
bound=()
# Processes still running inside the chroot (a command that timed out): ended by their id,
# roslaunch first gets SIGINT to stop its nodes.
stop_chrooted() {
  local sig pid pids
  for sig in INT TERM KILL; do
    pids=()
    for pid in /proc/[0-9]*; do
      [ "$(readlink "$pid/root" 2>/dev/null)" = "$mnt" ] && pids+=("${pid#/proc/}")
    done
    [ ${#pids[@]} -gt 0 ] || return 0
    echo "make docker-test: sending SIG$sig to ${#pids[@]} process(es) left in the chroot" >&2
    kill -s "$sig" "${pids[@]}" 2>/dev/null || true
    sleep 5
  done
}
cleanup() {
  local i
  [ -z "$mnt" ] || stop_chrooted
  for ((i = ${#bound[@]} - 1; i >= 0; i--)); do umount -l "${bound[$i]}" 2>/dev/null || true; done
  if [ -n "$ctr" ]; then
    podman umount "$ctr" >/dev/null 2>&1 || true
    podman rm -f "$ctr" >/dev/null 2>&1 || true
  fi
  rm -rf "$runs"
}
trap cleanup EXIT

workdir=$("$engine" image inspect --format '{{.Config.WorkingDir}}' "$image")
workdir="${workdir:-/ekf-dqn}"
t0=$(date +%s)

run_route() {
  echo "make docker-test: $engine run --rm -v $runs:$workdir/runs $image $cmd"
  timeout -s INT -k 60 "$limit" "$engine" run --rm -v "$runs:$workdir/runs" "$image" bash -c "$cmd"
}

bind() { # bind SOURCE TARGET-IN-IMAGE
  local target="$mnt$2"
  if [ -d "$1" ]; then mkdir -p "$target"; else [ -e "$target" ] || : >"$target"; fi
  mount --rbind "$1" "$target"
  mount --make-rslave "$target"
  bound+=("$target")
}

chroot_route() {
  [ "$engine" = podman ] ||
    { echo "make docker-test: the chroot route needs podman (docker run failed)" >&2; return 1; }
  [ "$(id -u)" -eq 0 ] || { echo "make docker-test: the chroot route needs root" >&2; return 1; }
  ctr=$(podman create "$image" true)
  mnt=$(podman mount "$ctr")
  local d env=()
  for d in /proc /dev /sys; do bind "$d" "$d"; done
  bind /etc/hosts /etc/hosts
  bind /etc/resolv.conf /etc/resolv.conf
  bind "$runs" "$workdir/runs"
  mkdir -p "$mnt/tmp" && chmod 1777 "$mnt/tmp"
  # The image's ENV (PATH, CATKIN_SPACE ...), as a container would have it.
  mapfile -t env < <(podman image inspect --format '{{range .Config.Env}}{{println .}}{{end}}' "$image" | sed '/^$/d')
  # The host's network: a ROS master port of its own, not the 11311 a roscore here may hold.
  local port
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  echo "make docker-test: chroot $mnt (podman mount of $image), in $workdir: $cmd"
  # shellcheck disable=SC2016  # $1 and $* are the inner shell's
  timeout -s INT -k 60 "$limit" chroot "$mnt" /usr/bin/env -i HOME=/root TERM="${TERM:-dumb}" "${env[@]}" \
    ROS_MASTER_URI="http://localhost:$port" \
    /bin/bash -c 'cd "$1" && shift && eval "$*"' bash "$workdir" "$cmd"
}

code=0
if [ "$route" = chroot ]; then
  chroot_route || code=$?
elif [ "$route" = run ]; then
  run_route || code=$?
else
  # Whether the engine starts containers at all: a failure of the test itself must not send
  # it down the other route.
  if "$engine" run --rm "$image" true >/dev/null 2>"$runs/.run_error"; then
    run_route || code=$?
  else
    echo "make docker-test: $engine run is refused here ($(tail -1 "$runs/.run_error")): the chroot route"
    rm -f "$runs/.run_error"
    chroot_route || code=$?
  fi
fi

# The command's own result, then what it left (for the default command: the episodes).
if [ $code -ne 0 ]; then
  echo "make docker-test: FAILED: '$cmd' exited $code after $(elapsed "$t0")" >&2
  exit 1
fi
if [ -z "${CMD:-}" ]; then
  csv="$runs/docker_test/episodes.csv"
  [ -f "$csv" ] || { echo "make docker-test: FAILED: the run wrote no $csv" >&2; exit 1; }
  rows=$(($(wc -l <"$csv") - 1))
  [ "$rows" -eq "$episodes" ] || {
    echo "make docker-test: FAILED: $csv has $rows episode rows, expected $episodes" >&2
    exit 1
  }
  echo "make docker-test: passed: $episodes episodes in episodes.csv, $(elapsed "$t0") in $image ($engine)"
else
  echo "make docker-test: passed: '$cmd' exited 0 after $(elapsed "$t0") in $image ($engine)"
fi
