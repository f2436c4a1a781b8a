#!/usr/bin/env bash
# Installs empty stand-ins for packages that a runtime package depends on by a packaging slip
# and that nothing at run time uses, held so apt never swaps the real one in:
#   python3-pythran       python3-scipy depends on it, but pythran is the compiler scipy's
#                         extensions were built with; with it come g++, boost and Python
#                         headers (~400 MB)
#   libgeometry-msgs-dev  python3-nav-msgs depends on the C++ headers of geometry_msgs, and
#                         through them on boost and libc headers (~210 MB)
# Each stand-in's version is the archive's with "+standin" (sorts above it), so every
# versioned dependency on it still holds. Needs apt's lists (apt-get update) first.
set -euo pipefail
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
debs=()
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(python3-pythran libgeometry-msgs-dev)
for p in "${names[@]}"; do
  version=$(apt-cache show --no-all-versions "$p" | sed -n 's/^Version: //p' | head -1)
  arch=$(apt-cache show --no-all-versions "$p" | sed -n 's/^Architecture: //p' | head -1)
  [ -n "$version" ] || { echo "stand_ins: apt knows no $p (apt-get update first?)" >&2; exit 1; }
  mkdir -p "$work/$p/DEBIAN"
  cat >"$work/$p/DEBIAN/control" <<CONTROL
Package: $p
Version: $version+standin
Architecture: $arch
Maintainer: ekf-dqn docker image <root@localhost>
Description: empty stand-in for $p
 Installed by the ekf-dqn image (docker/stand_ins.sh): a runtime package depends on $p,
 which nothing at run time uses.
CONTROL
  dpkg-deb --build "$work/$p" "$work/$p.deb" >/dev/null
  debs+=("$work/$p.deb")
done
dpkg -i "${debs[@]}"
for d in "${debs[@]}"; do apt-mark hold "$(dpkg-deb -f "$d" Package)"; done
