#!/usr/bin/env bash
# Installs the Debian 12 packages the engine, its tools and its tests need.
# Idempotent: packages already present are left alone. Uses sudo when not root.
set -euo pipefail

packages=(
    build-essential cmake pkg-config        # toolchain
    libglm-dev                               # vectors, matrices, quaternions
    libglfw3-dev libgl-dev                   # window back end (viewer)
    libosmesa6-dev libgl1-mesa-dri           # headless back end (sg render, golden tests)
    libtinygltf-dev libstb-dev               # glTF import and export, PNG
    libimgui-dev                             # viewer panels
    nlohmann-json3-dev                       # scene files, sg rotation
    libgtest-dev libgmock-dev                # unit tests
    libbenchmark-dev                         # benchmarks
    xvfb xauth                               # viewer tests without a display
    clang libclang-rt-dev                    # the glTF fuzzer (libFuzzer)
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages already installed"
    exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
