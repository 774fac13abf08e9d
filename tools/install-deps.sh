#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those missing, and
# the LAMMPS headers that Debian's liblammps-dev does not ship (fmt/*.h,
# fix_neigh_history.h, lammpsplugin.h; the granular styles' pair_gran_hooke_history.h,
# pair_granular.h, fix_wall_gran.h and pair_hybrid.h, whose settings the compute reads), taken from the Debian source package of the installed
# LAMMPS into $FRICTION_LAMMPS_HEADERS (default
# /usr/local/share/friction-lammps-headers), outside the repository.
# Nothing of LAMMPS or fmt is copied into the repository.
# liggghts-doc carries LIGGGHTS' tutorials (test_tutorials, tools/friction tutorials);
# lammps-examples LAMMPS' granular inputs (test_lammps_examples, tools/friction lammps-examples).
set -euo pipefail
pkgs=(cmake g++ make libgtest-dev liggghts libliggghts-dev liggghts-doc openmpi-bin libopenmpi-dev
      lammps liblammps-dev lammps-examples xz-utils
      python3 python3-numpy python3-scipy python3-matplotlib valgrind)
sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---- LAMMPS headers missing from liblammps-dev, from the source package of the installed version
dest=${FRICTION_LAMMPS_HEADERS:-/usr/local/share/friction-lammps-headers}
fail() { echo "install-deps.sh: ERROR: $*" >&2; exit 1; }
src_version=$(dpkg-query -W -f='${source:Version}' liblammps0 2>/dev/null) ||
  fail "liblammps0 is not installed"
if [ -f "$dest/VERSION" ] && [ "$(cat "$dest/VERSION")" = "$src_version" ] &&
   [ -f "$dest/fmt/format.h" ] && [ -f "$dest/fix_neigh_history.h" ] && [ -f "$dest/plugin/lammpsplugin.h" ] &&
   [ -f "$dest/fix_wall_gran.h" ] && [ -f "$dest/pair_gran_hooke_history.h" ] && [ -f "$dest/pair_hybrid.h" ] &&
   [ -f "$dest/pair_granular.h" ]; then
  exit 0  # already there, for this version
fi
echo "fetching the LAMMPS headers liblammps-dev lacks from Debian's source package lammps $src_version"
# apt-get source needs a deb-src entry: add one with the URIs and suites of the
# machine's Debian list (deb822 format, Debian 12's default) if none answers.
if ! apt-cache showsrc lammps 2>/dev/null | grep -q '^Package: lammps'; then
  list=/etc/apt/sources.list.d/debian.sources
  [ -f "$list" ] || fail "no deb-src entry for lammps and no $list to derive one from; add a 'deb-src' line for Debian bookworm to your apt sources"
  sed 's/^Types: deb$/Types: deb-src/' "$list" | $sudo_cmd tee /etc/apt/sources.list.d/friction-deb-src.sources >/dev/null
  $sudo_cmd apt-get update -qq
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"  # apt's sandbox user must be able to write here
(cd "$work" && apt-get source --download-only "lammps=$src_version" >apt-source.log 2>&1) ||
  fail "apt-get source could not fetch the source of the installed lammps $src_version (is that version still \
in the archive? 'apt-cache showsrc lammps' lists what is offered; upgrade lammps and liblammps-dev to a version \
whose source is offered): $(tail -2 "$work/apt-source.log")"
orig=$(ls "$work"/lammps_*.orig.tar.* 2>/dev/null | head -1)
[ -n "$orig" ] || fail "no orig tarball among the downloaded source files of lammps $src_version"
grep -q "^Version: $src_version\$" "$work"/lammps_*.dsc ||
  fail "the downloaded source is not version $src_version: $(grep '^Version:' "$work"/lammps_*.dsc)"
mkdir "$work/x"
tar -xf "$orig" -C "$work/x" --wildcards '*/src/fmt/*.h' '*/src/fix_neigh_history.h' '*/src/version.h' \
  '*/src/lammpsplugin.h' '*/src/pair_hybrid.h' '*/src/GRANULAR/fix_wall_gran.h' \
  '*/src/GRANULAR/pair_gran_hooke_history.h' '*/src/GRANULAR/pair_granular.h' \
  $(for h in /usr/include/lammps/*.h; do echo "*/src/$(basename "$h")"; done)
srcdir=$(ls -d "$work"/x/*/src)
# The source must be the one the headers and the library were built from:
# every header liblammps-dev ships must be identical to the source's.
for h in /usr/include/lammps/*.h; do
  cmp -s "$h" "$srcdir/$(basename "$h")" ||
    fail "$h differs from $(basename "$h") of the source package lammps $src_version: not the installed version"
done
$sudo_cmd rm -rf "$dest"
$sudo_cmd mkdir -p "$dest/fmt" "$dest/check" "$dest/plugin"
$sudo_cmd cp "$srcdir"/fmt/*.h "$dest/fmt/"
$sudo_cmd cp "$srcdir/fix_neigh_history.h" "$srcdir/pair_hybrid.h" "$srcdir/GRANULAR/fix_wall_gran.h" \
  "$srcdir/GRANULAR/pair_gran_hooke_history.h" "$srcdir/GRANULAR/pair_granular.h" "$dest/"
$sudo_cmd cp "$srcdir/version.h" "$dest/check/version.h"  # read by CMake to check the version, not included
# the plugin interface (LAMMPS' PLUGIN package, not built into Debian's LAMMPS):
# libfriction_lammps_styles.so has the lammpsplugin_init entry point of a
# LAMMPS built with it (`plugin load`)
$sudo_cmd cp "$srcdir/lammpsplugin.h" "$dest/plugin/lammpsplugin.h"
echo "$src_version" | $sudo_cmd tee "$dest/VERSION" >/dev/null
echo "LAMMPS headers for $src_version in $dest"
