#!/usr/bin/env bash
# ./test.sh          install what is missing (including Blender and the glTF validator), build, run
#                    every test through ctest (GUI tests under xvfb-run when there is no display)
# ./test.sh --asan   the same with address + undefined-behaviour sanitizers (core and CLI, no GUI)
# Under CI (CI=true) the `ci` preset is used: Release with warnings as errors.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

preset=release
[[ "${CI:-}" == "true" ]] && preset=ci
ctest_args=()
for arg in "$@"; do
  case "$arg" in
    --asan) preset=asan ;;
    -h|--help) sed -n '2,5p' "$0" | sed 's/^# //'; exit 0 ;;
    *) ctest_args+=("$arg") ;;
  esac
done

scripts/install-deps.sh test
binary_dir="build"
case "$preset" in ci) binary_dir="build-ci" ;; asan) binary_dir="build-asan" ;; esac
if [[ ! -f "$binary_dir/CMakeCache.txt" ]]; then
  cmake --preset "$preset"
fi
cmake --build --preset "$preset"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
run=(ctest --test-dir "$binary_dir" --output-on-failure -j2 --timeout 1200 "${ctest_args[@]}")
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "${run[@]}"
fi
exec "${run[@]}"
