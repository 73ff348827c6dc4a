#!/usr/bin/env bash
# Installs the system packages Choros needs, only those missing. Debian/Ubuntu (apt-get).
#   scripts/install-deps.sh build   compiler, CMake, Qt 6 and the libraries (what ./run.sh needs)
#   scripts/install-deps.sh test    the above plus Xvfb, Blender, Node.js, the pinned glTF validator,
#                                   clang-format (the style test), and clang with libFuzzer and
#                                   llvm-symbolizer (the fuzz preset)
# As root it runs apt-get; otherwise sudo when available; otherwise it prints the one command to run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-build}"

build_packages=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-multimedia-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools qt6-translations-l10n libgl-dev libgl1-mesa-dri libglx-mesa0
  libeigen3-dev libfftw3-dev libassimp-dev libtinygltf-dev nlohmann-json3-dev
  libaubio-dev libsndfile1-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
)
test_packages=(xvfb xauth mesa-utils assimp-utils blender python3-numpy nodejs npm clang-format
  clang libclang-rt-14-dev llvm-14)

packages=("${build_packages[@]}")
if [[ "$mode" == "test" ]]; then packages+=("${test_packages[@]}"); fi

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: this is not a Debian/Ubuntu system; install the equivalents of:" >&2
  echo "  ${packages[*]}" >&2
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  if [[ "$p" == nodejs || "$p" == npm ]] && command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
    continue  # a Node.js from elsewhere (nvm, NodeSource) is fine
  fi
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  cmd=(apt-get install -y --no-install-recommends "${missing[@]}")
  if [[ $EUID -eq 0 ]]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && "${cmd[@]}"
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive "${cmd[@]}"
  else
    echo "install-deps: missing packages. Run this once, then try again:" >&2
    echo "  sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

if [[ "$mode" == "test" && -f "$here/tests/interop/validator/package-lock.json" ]]; then
  validator="$here/tests/interop/validator"
  if [[ ! -d "$validator/node_modules/gltf-validator" || "$validator/package-lock.json" -nt "$validator/node_modules/.package-lock.json" ]]; then
    echo "install-deps: installing the pinned Khronos glTF validator (npm ci)"
    (cd "$validator" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
