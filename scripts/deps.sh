#!/usr/bin/env bash
# Installs the Debian 12 packages HandView needs; quiet, idempotent, does nothing when all are present.
set -euo pipefail

# fonts-wqy-microhei: the glyphs of the studio's zh_CN translation (DejaVu has no Chinese); libfontconfig-dev:
# the charts find that font through fontconfig, as VTK's own fonts have no Chinese either.
# desktop-file-utils, appstream: the install test validates the desktop entry and the metainfo with them.
# libavformat-dev & co.: Azure Kinect recordings (.mkv) are Matroska files.
# librosbag-storage-dev, libsensor-msgs-dev, libstd-msgs-dev: RealSense recordings (.bag) are ROS bags;
# librcpputils-dev and libament-index-cpp-dev hold headers rosbag/bag.h reaches that its package omits.
packages=(
  build-essential cmake git pkg-config ninja-build
  qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libvtk9-dev libpcl-dev libopencv-dev
  libtorch-dev libopenblas0-pthread libeigen3-dev
  nlohmann-json3-dev libcli11-dev libmatio-dev libhdf5-dev libbenchmark-dev googletest libgtest-dev
  xvfb xauth mesa-utils libgl1-mesa-dri libgl-dev fonts-dejavu-core fonts-wqy-microhei libfontconfig-dev
  patchelf python3 python3-torch clang-format-14
  desktop-file-utils appstream
  libavformat-dev libavcodec-dev libavutil-dev
  librosbag-storage-dev libsensor-msgs-dev libstd-msgs-dev librcpputils-dev libament-index-cpp-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing ${#missing[@]} missing package(s): ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
