#!/usr/bin/env bash
# Installs what ltt needs to build, test and draw its figures, from Debian packages only.
# Idempotent: packages already present are left alone, and apt is only asked when
# something is missing.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config ccache
  libcli11-dev libfmt-dev nlohmann-json3-dev libtomlplusplus-dev
  libsqlite3-dev sqlite3 libboost-math-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  libcpp-httplib-dev
  # the figure scripts (scripts/plot_*.py: t quantiles from scipy)
  python3 python3-numpy python3-matplotlib python3-scipy
  # the browser test of `ltt play`: headless Chromium driven over the DevTools protocol
  chromium python3-websocket
  # import ltt: the Python module, its tests, and the deep-RL example's PyTorch
  pybind11-dev python3-pybind11 python3-pytest python3-torch
  # pip install --no-build-isolation . (pyproject.toml), into a virtual environment
  python3-pip python3-setuptools python3-wheel python3-venv
  # CI's checks: the formatting check, clang-tidy (scripts/tidy.sh) and the fuzzers
  # (clang's libFuzzer)
  clang-format clang-tidy clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
