#!/bin/sh
# Installs the Debian 12 packages HIL Bench needs, only those missing. Needs root (or sudo).
set -eu
packages="cmake g++ make pkg-config qt6-base-dev qt6-charts-dev libqcustomplot-dev libgsl-dev
libeigen3-dev libboost-dev libqt6opengl6-dev libxkbcommon-dev fonts-dejavu-core xvfb xauth rt-tests
util-linux clang-format slurm-wlm munge libsodium-dev libcomedi-dev iproute2 libqt6svg6 dpkg-dev file libzip-dev libxml2-dev binutils"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "install-deps: installing$missing"
as_root=""
[ "$(id -u)" -eq 0 ] || as_root="sudo"
$as_root apt-get update -qq
DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends $missing
