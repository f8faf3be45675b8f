#!/usr/bin/env bash
# Debian's source package NAME (its patches applied), unpacked once into
# ${GLASS_CACHE:-$HOME/.cache/glass}/src/NAME (outside the clone, kept for the next run),
# through a private apt configuration (scripts/private_apt.sh: this machine's Debian sources
# need no deb-src line). Prints the folder.
#   bash scripts/debian_source.sh meshoptimizer    # what GLASS_MESHOPTIMIZER_SOURCE names
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/private_apt.sh
name=${1:?usage: debian_source.sh NAME}
cache=${GLASS_CACHE:-$HOME/.cache/glass}
dest=$cache/src/$name
if [ ! -f "$dest/.complete" ]; then
  command -v dpkg-source >/dev/null || { echo "debian_source: dpkg-source is missing (apt-get install dpkg-dev)" >&2; exit 1; }
  work=$cache/src/.$name.tmp
  rm -rf "$work" "$dest"
  mkdir -p "$work"
  private_apt "$(dpkg --print-architecture)" "$cache/apt-src" update
  (cd "$work" && private_apt "$(dpkg --print-architecture)" "$cache/apt-src" source "$name" >/dev/null 2>&1) ||
    { echo "debian_source: apt-get source $name failed" >&2; exit 1; }
  tree=$(find "$work" -maxdepth 1 -mindepth 1 -type d | head -1)
  [ -n "$tree" ] || { echo "debian_source: apt-get source $name unpacked nothing" >&2; exit 1; }
  mv "$tree" "$dest"
  touch "$dest/.complete"
  rm -rf "$work"
fi
echo "$dest"
