#!/usr/bin/env bash
# ./run.sh [FILE]        install what is missing, build (Release), open the editor on FILE or the sample
# ./run.sh --build-only  stop after the build
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

build_only=0
args=()
for arg in "$@"; do
  case "$arg" in
    --build-only) build_only=1 ;;
    -h|--help) sed -n '2,3p' "$0" | sed 's/^# //'; exit 0 ;;
    *) args+=("$arg") ;;
  esac
done

scripts/install-deps.sh build
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake --preset release
fi
cmake --build --preset release

if ((build_only)); then
  echo "built: build/bin/choros build/bin/choros-cli build/bin/choros-bench"
  exit 0
fi
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]]; then
  echo "run.sh: no display found (DISPLAY and WAYLAND_DISPLAY are unset)." >&2
  echo "  On a headless machine run:  xvfb-run -a -s \"-screen 0 1600x1000x24\" ./run.sh ${args[*]:-}" >&2
  echo "  The command-line tool works without a display: build/bin/choros-cli --help" >&2
  exit 1
fi
exec build/bin/choros "${args[@]}"
