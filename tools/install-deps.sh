#!/usr/bin/env bash
# Installs the Debian 12 packages this project needs, only those missing.
set -euo pipefail
pkgs=(cmake g++ make libgtest-dev liggghts libliggghts-dev openmpi-bin libopenmpi-dev
      python3 python3-numpy python3-scipy python3-matplotlib valgrind)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
