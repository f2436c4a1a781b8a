#!/usr/bin/env bash
# The Debian packages whose shared libraries the install space's binaries load, one a line
# (the Dockerfile's build stage writes them, its runtime stage installs just these):
#   docker/runtime_libs.sh catkin_ws/install
# With --check, lists nothing and fails when a library cannot be found (the runtime stage
# runs it once its packages are in).
set -euo pipefail
check=false
[ "${1:-}" = --check ] && { check=true; shift; }
space="$(realpath "${1:?usage: runtime_libs.sh [--check] INSTALL_SPACE}")"

set +u
# shellcheck disable=SC1091
source "$space/setup.bash"
set -u

elfs=()
while IFS= read -r -d '' f; do
  # ELF magic: 0x7f 'E' 'L' 'F'
  [ "$(head -c 4 "$f" | od -An -c | tr -d ' ')" = '177ELF' ] && elfs+=("$f")
done < <(find "$space" -type f \( -perm -u+x -o -name '*.so*' \) -print0)
[ ${#elfs[@]} -gt 0 ] || { echo "runtime_libs: no binaries under $space" >&2; exit 1; }

if $check; then
  missing=$(for f in "${elfs[@]}"; do ldd "$f" | sed -n "s|^\s*\(\S*\) => not found|$f: \1|p"; done)
  [ -z "$missing" ] || { printf 'runtime_libs: not found:\n%s\n' "$missing" >&2; exit 1; }
  echo "runtime_libs: all libraries of ${#elfs[@]} binaries found" >&2
  exit 0
fi

# Every resolved library outside the install space, then the package that owns it (dpkg
# knows a file by the path its package ships it under: /usr/lib or /lib).
for f in "${elfs[@]}"; do ldd "$f"; done | awk '$2 == "=>" && $3 ~ /^\// {print $3}' | sort -u |
  while read -r lib; do
    [[ $lib == "$space"/* ]] && continue
    real="$(realpath "$lib")"
    owner=""
    for path in "$lib" "$real" "${lib#/usr}" "${real#/usr}" "/usr$lib" "/usr$real"; do
      owner=$(dpkg -S "$path" 2>/dev/null | grep -v '^diversion' | head -1) && [ -n "$owner" ] && break
    done
    [ -n "$owner" ] || { echo "runtime_libs: no package owns $lib" >&2; exit 1; }
    echo "${owner%%:*}"
  done | sort -u
