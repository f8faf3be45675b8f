#!/usr/bin/env bash
# An arm64 (aarch64) sysroot for cross-building Glass's library and golden tests
# (cmake/aarch64-linux-gnu.cmake). Prints its folder.
#
# Debian's arm64 packages cannot be installed beside the amd64 ones (multiarch would remove
# amd64's libopenimageio-dev and the GDAL/OpenCV libraries it pulls in: they are not
# Multi-Arch: same), so they are downloaded through a private apt configuration
# (scripts/private_apt.sh: its own lists and an empty package status, Architecture arm64; the
# system's apt and dpkg state is not touched) and unpacked with dpkg-deb -x.
#
# The sysroot is ${GLASS_CACHE:-$HOME/.cache/glass}/arm64/sysroot, outside the clone, so that a
# second run (or CI's next clone on the same machine) downloads nothing; it is made again when
# the package list below changes (its hash names the folder the link points to).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/private_apt.sh

# What the library and the golden test programs link against (their dependencies follow).
packages=(libc6-dev libstdc++-12-dev libopenimageio-dev libgtest-dev libgmock-dev libtinyobjloader-dev libtinygltf-dev
          nlohmann-json3-dev libglm-dev)
cache=${GLASS_CACHE:-$HOME/.cache/glass}/arm64
recipe=2  # raised when what this script does to the packages changes
key=$(printf '%s\n' "${packages[@]}" "$(cat /etc/debian_version)" "$recipe" | sha256sum | cut -c1-12)
sysroot=$cache/sysroot-$key
if [ ! -f "$sysroot/.complete" ]; then
  start=$SECONDS
  private_apt arm64 "$cache/apt" update
  private_apt arm64 "$cache/apt" install -y --download-only --no-install-recommends "${packages[@]}" >/dev/null
  debs=("$cache"/apt/var/cache/apt/archives/*.deb)
  rm -rf "$sysroot.tmp"
  mkdir -p "$sysroot.tmp"
  for deb in "${debs[@]}"; do dpkg-deb -x "$deb" "$sysroot.tmp"; done
  # Absolute symbolic links in the packages (libm.so -> /lib/aarch64-linux-gnu/libm.so.6) would
  # name the build machine's own files: made relative, inside the sysroot.
  find "$sysroot.tmp" -type l -lname '/*' | while read -r link; do
    ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$sysroot.tmp$(readlink "$link")")" "$link"
  done
  # What update-alternatives would have linked (libopencv_core needs libblas.so.3 and liblapack.so.3).
  for alt in blas lapack; do
    for lib in "$sysroot.tmp/usr/lib/aarch64-linux-gnu/$alt"/lib*.so.*; do
      [ -e "$lib" ] && [ ! -e "$sysroot.tmp/usr/lib/aarch64-linux-gnu/$(basename "$lib")" ] &&
        ln -s "$alt/$(basename "$lib")" "$sysroot.tmp/usr/lib/aarch64-linux-gnu/$(basename "$lib")"
    done
  done
  touch "$sysroot.tmp/.complete"
  rm -rf "$sysroot"
  mv "$sysroot.tmp" "$sysroot"
  echo "arm64_sysroot: ${#debs[@]} packages ($(du -sm "$cache/apt/var/cache/apt/archives" | cut -f1) MB)" \
       "downloaded and unpacked in $((SECONDS - start)) s" >&2
  rm -f "$cache"/apt/var/cache/apt/archives/*.deb
  find "$cache" -maxdepth 1 -name 'sysroot-*' ! -name "sysroot-$key" -exec rm -rf {} +  # an older recipe's
fi
ln -sfn "sysroot-$key" "$cache/sysroot"
echo "$cache/sysroot"
