#!/usr/bin/env bash
# Installs the Debian packages corticomap builds against, but only those that are missing.
# Idempotent: when everything is present it only runs `dpkg-query` and exits.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libvtk9-dev libcgal-dev libembree-dev libboost-dev
  libboost-program-options-dev libboost-iostreams-dev zlib1g-dev nlohmann-json3-dev libpugixml-dev
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  python3-dev python3-venv
  libgtest-dev libbenchmark-dev xvfb xauth
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing Debian packages: ${missing[*]}" >&2
  echo "install-deps: run 'sudo apt-get install ${missing[*]}' or run make as root" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
