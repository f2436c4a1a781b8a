# shellcheck shell=bash
# Sourced by docker/build_image.sh and docker/test_image.sh: picks the container engine.
# ENGINE=docker|podman forces one; otherwise docker when its daemon answers, else podman
# (installed with apt when missing). Sets `engine`.
engine_pick() {
  if [ -n "${ENGINE:-}" ]; then
    engine="$ENGINE"
  elif command -v docker >/dev/null && docker info >/dev/null 2>&1; then
    engine=docker
  else
    engine=podman
    command -v podman >/dev/null || apt_install podman
  fi
  case "$engine" in
    docker | podman) ;;
    *) echo "ENGINE must be docker or podman, got '$engine'" >&2; exit 2 ;;
  esac
}

apt_install() {
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "installing $* with apt"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "$@"
}

# Seconds since $1 (date +%s), as "Mm SSs".
elapsed() {
  local s=$(($(date +%s) - $1))
  printf '%dm %02ds' $((s / 60)) $((s % 60))
}
