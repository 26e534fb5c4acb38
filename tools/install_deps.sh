#!/usr/bin/env bash
# Install the Debian 12 packages swarmhh builds with, if any is missing, and
# make the project-local Python environment .venv/ (Debian's python3 with its
# packages, plus tools/python-requirements.txt: LCM's Python module, which
# Debian 12 does not ship, PettingZoo and Gymnasium) if it is missing or out
# of date, with the release build's swarmhh package on its path.
# Idempotent and non-interactive: with everything present it changes nothing.
set -euo pipefail
cd "$(dirname "$0")/.."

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
  python3-venv                        # .venv/ below (tools/swarmhh-log, the swarmhh package)
  pybind11-dev python3-pybind11 python3-dev  # the swarmhh Python package's bindings (python/)
  chromium python3-pil                # swarmhh-view's browser test (headless) and its pixel checks
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
else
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
fi

# .venv/: always Debian's /usr/bin/python3 (another python3 may come first on
# PATH), with its system packages visible (numpy, pytest, ...). It is up to
# date when it holds a copy of the requirements it was made from and imports
# them; otherwise it is made anew, so a changed pin never mixes with the old.
venv=.venv
requirements=tools/python-requirements.txt
stamp="$venv/swarmhh-requirements.txt"
if cmp -s "$requirements" "$stamp" && "$venv/bin/python3" -c 'import lcm, pettingzoo, gymnasium' 2>/dev/null; then
  echo "install_deps: $venv up to date ($requirements)"
else
  echo "install_deps: making $venv from $requirements"
  /usr/bin/python3 -m venv --clear --system-site-packages "$venv"
  "$venv/bin/python3" -m pip install --quiet --disable-pip-version-check --no-input \
    --require-hashes --only-binary=:all: --no-deps -r "$requirements"
  "$venv/bin/python3" -c 'import lcm, pettingzoo, gymnasium'
  cp "$requirements" "$stamp"
fi

# The swarmhh package (python/) is assembled by the release build in
# build/release/python/swarmhh; a .pth file puts that folder on .venv's path,
# so `.venv/bin/python3 -c "import swarmhh"` works once the build has run
# (tools/main.sh and tools/test.sh build it), with no install step.
site=$("$venv/bin/python3" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
pth="$site/swarmhh.pth"
want="$PWD/build/release/python"
if [ "$(cat "$pth" 2>/dev/null)" != "$want" ]; then
  echo "$want" > "$pth"
  echo "install_deps: $pth -> $want"
fi
