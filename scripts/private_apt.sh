# private_apt ARCH ROOT APT-GET-ARGS...: apt-get with a configuration of its own under ROOT (its
# own package lists and cache, an empty package status, Architecture ARCH), made from this
# machine's Debian sources (/etc/apt/sources.list.d/*.sources, deb822) with their source
# packages (deb-src) added. The system's apt and dpkg state is not touched, so it can download
# another architecture's packages that multiarch could not install beside the machine's own,
# and source packages where the machine's sources have no deb-src. Sourced by
# scripts/arm64_sysroot.sh and scripts/debian_source.sh.
private_apt() {
  local arch=$1 root=$2
  shift 2
  if [ ! -f "$root/.configured" ]; then
    mkdir -p "$root"/etc/apt/sources.list.d "$root"/etc/apt/preferences.d "$root"/var/lib/dpkg \
             "$root"/var/lib/apt/lists/partial "$root"/var/cache/apt/archives/partial
    : >"$root"/var/lib/dpkg/status
    local found=false f
    for f in /etc/apt/sources.list.d/*.sources; do
      [ -f "$f" ] && grep -q "debian-archive-keyring" "$f" || continue
      sed -e '/^Architectures:/d' -e "s/^Types:.*/Types: deb deb-src\nArchitectures: $arch/" "$f" \
        >"$root/etc/apt/sources.list.d/$(basename "$f")"
      found=true
    done
    $found || { echo "private_apt: no Debian sources (deb822, debian-archive-keyring) in /etc/apt/sources.list.d" >&2; return 1; }
    touch "$root/.configured"
  fi
  local opts=(-o "Dir::Etc=$root/etc/apt" -o "Dir::Etc::sourcelist=/dev/null" -o "Dir::Etc::sourceparts=$root/etc/apt/sources.list.d"
              -o "Dir::Etc::Trusted=/etc/apt/trusted.gpg" -o "Dir::Etc::TrustedParts=/etc/apt/trusted.gpg.d"
              -o "Dir::State=$root/var/lib/apt" -o "Dir::State::status=$root/var/lib/dpkg/status"
              -o "Dir::Cache=$root/var/cache/apt" -o "APT::Architecture=$arch" -o "APT::Architectures::=$arch"
              -o "Debug::NoLocking=1" -o "APT::Sandbox::User=root" -qq)
  apt-get "${opts[@]}" "$@"
}
