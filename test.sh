#!/usr/bin/env bash
# ./test.sh           install what is missing (including Blender, the glTF validator and clang), build,
#                     run every test through ctest (GUI tests under xvfb-run when there is no
#                     display), then each fuzzer for 25 s (build-fuzz; skipped without clang's
#                     libFuzzer or ../shared/data, and when ctest arguments such as -R are given)
# ./test.sh --asan    the same with address + undefined-behaviour sanitizers (core and CLI, no GUI)
# ./test.sh --tsan    ThreadSanitizer (build-tsan): the editor's worker and loader tests and the core
#                     task tests only; slow, not part of CI
# ./test.sh --no-fuzz skip the fuzzers
# ./test.sh --quick   the fast loop: builds only the core and CLI test programs (no editor, no
#                     benchmarks) and runs the tests labelled core and cli (no GUI, no Blender or
#                     validator, no fuzzers); other ctest arguments may follow
# Under CI (CI=true) the `ci` preset is used: Release with warnings as errors.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

preset=release
[[ "${CI:-}" == "true" ]] && preset=ci
fuzz=1
quick=0
ctest_args=()
for arg in "$@"; do
  case "$arg" in
    --asan) preset=asan ;;
    --tsan) preset=tsan; fuzz=0 ;;
    --no-fuzz) fuzz=0 ;;
    --quick) quick=1; fuzz=0 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# //'; exit 0 ;;
    *) ctest_args+=("$arg") ;;
  esac
done
((${#ctest_args[@]})) && fuzz=0

scripts/install-deps.sh test
binary_dir="build"
case "$preset" in ci) binary_dir="build-ci" ;; asan) binary_dir="build-asan" ;; tsan) binary_dir="build-tsan" ;; esac
if [[ ! -f "$binary_dir/CMakeCache.txt" ]]; then
  cmake --preset "$preset"
fi
build_args=()
((quick)) && build_args=(--target quick_tests)
cmake --build --preset "$preset" "${build_args[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
run=(ctest --test-dir "$binary_dir" --output-on-failure -j2 --timeout 1200)
if [[ "$preset" == tsan ]]; then
  # The threads of the editor: pipeline worker, recompute, take/project/music loaders, solver builds,
  # fidelity meter, and the viewport test whose use-after-free TSan found; TaskContext in test_base.
  # Each suppression in tests/tsan.supp says why it is safe.
  # history_size=7: enough history to restore both stacks of a report (with the default, the worker
  # side of a hand-over is often "failed to restore the stack" and no suppression can match it).
  export TSAN_OPTIONS="suppressions=$PWD/tests/tsan.supp second_deadlock_stack=1 history_size=7 ${TSAN_OPTIONS:-}"
  run+=(-R '^(TaskContext|PipelineWorker|RecomputeController|TaskStatusWidget|ClipLoadingTest|ProjectLoadingTest|SegmentationCache|MusicLoader|MusicAnalysisCache|MusicController|DanceQuality|ViewportClipLifetime)\.')
  # Left out: tests that time the UI thread or compare speeds, and the big-file loads, which TSan's
  # 5-15x slowdown turns into failures or timeouts that say nothing about threads. The pin-edit
  # recompute test expects a drag's edits to come faster than the worker's idle rebase starts: under
  # TSan each edit takes 2-3 s, so the rebase starts between them (its threads ran clean).
  run+=(-E 'BigBvhLoads|BigProjectLoads|UiThreadStaysResponsive|RealSalsaTake|PinEditResultsComeFromTheCache')
fi
((quick)) && run+=(-L '^(core|cli)$')
run+=("${ctest_args[@]}")
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]]; then
  run=(xvfb-run -a -s "-screen 0 1600x1000x24" "${run[@]}")
fi
status=0
"${run[@]}" || status=$?

# The fuzzers: a short fixed-seed run of each harness (fuzz/run_fuzzer.sh; the long run is
# `cmake --build --preset fuzz --target fuzz_long`).
if ((fuzz)); then
  if [[ ! -d ../shared/data ]]; then
    echo "test.sh: fuzzers skipped: no ../shared/data to seed them from"
  elif ! fuzz/run_fuzzer.sh --check; then
    echo "test.sh: fuzzers skipped: clang++ cannot link a libFuzzer binary (clang, libclang-rt-14-dev)"
  else
    [[ -f build-fuzz/CMakeCache.txt ]] || cmake --preset fuzz
    cmake --build --preset fuzz
    ctest --preset fuzz -j2 || status=1
    cat build-fuzz/fuzz/ctest/logs/*/summary.txt 2>/dev/null || true
  fi
fi
exit "$status"
