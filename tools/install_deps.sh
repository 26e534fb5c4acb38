#!/usr/bin/env bash
# Install the Debian 12 packages swarmhh builds with, if any is missing.
# Idempotent and non-interactive: with everything present it changes nothing.
set -euo pipefail

packages=(
  cmake ninja-build make gcc g++ pkg-config
  clang libclang-rt-14-dev            # the host preset and libFuzzer
  libbox2d-dev libode-dev             # physics backends
  liblcm-dev liblcm-bin libglib2.0-dev  # LCM (its .pc needs glib), lcm-gen, log tools
  libcmocka-dev libeigen3-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
  libcairo2-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev  # simulator: pictures, CLI, scenario files
  python3 python3-numpy python3-scipy python3-matplotlib python3-tqdm  # campaigns and reports
  python3-pytest python3-dask python3-distributed
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo -n)
  else
    echo "install_deps: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
