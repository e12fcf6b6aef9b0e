#!/usr/bin/env bash
# Installs, from Debian 12's packages, everything the build, the tests and the
# pipeline need. Idempotent: packages already present are not touched.
# slurm-wlm, munge and parallel (about 6 MB, 20 s) are for the pipeline's
# cluster test (tests/python/test_pipeline_cluster.py), which runs a private
# Slurm and GNU parallel's sem; their services are not started here.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ccache clang
  libopenimageio-dev openimageio-tools libopenexr-dev openexr libdeflate-dev libxxhash-dev
  libglm-dev libcli11-dev libtinyobjloader-dev libglew-dev libegl-dev libgl-dev libglfw3-dev
  libegl-mesa0 libgl1-mesa-dri
  libgtest-dev googletest
  python3 python3-openimageio python3-numpy python3-matplotlib python3-pytest
  imagemagick-6.q16hdri imagemagick libmagickcore-6.q16hdri-6-extra fonts-dejavu-core
  blender-data xvfb xauth
  slurm-wlm munge parallel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
