#!/usr/bin/env bash
# fuzz/run_fuzzer.sh [options] NAME...   runs the libFuzzer harnesses of the fuzz preset
#   NAME            bvh, project, audio, assimp, or all (one after the other)
#   --seconds N     how long each harness runs (default 600)
#   --jobs J        parallel fuzzing processes per harness (default 1)
#   --fixed-seed    the same mutations every run from a fresh corpus (the short ctest run)
#   --bin-dir D     the fuzz_* executables (default build-fuzz/bin)
#   --shared D      the shared data; its files of the harness's formats are the seeds (default
#                   ../shared); when it is absent the script exits 77 (ctest: skipped)
#   --work-dir D    seeds, corpora, crash files and logs (default build-fuzz/fuzz)
#   --check         exit 0 when clang++ can build a libFuzzer binary, else 1 (nothing is run)
# Seeds: the shared files are linked (never copied) into WORK/seeds/NAME, beside the small
# hand-written seeds in fuzz/seeds/NAME (and the BVH test corpus). New inputs go to
# WORK/corpus/NAME, kept between runs (a --fixed-seed run starts from an empty one). A crash, leak,
# timeout or out-of-memory input is saved as WORK/crashes/NAME-<kind>-<sha1>; reproduce it with
# `build-fuzz/bin/fuzz_NAME FILE`, then turn it into a regression test.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"

seconds=600 jobs=1 fixed_seed=0
bin_dir="$root/build-fuzz/bin" shared="$root/../shared" work="$root/build-fuzz/fuzz"
names=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --fixed-seed) fixed_seed=1 ;;
    --bin-dir) bin_dir="$2"; shift ;;
    --shared) shared="$2"; shift ;;
    --work-dir) work="$2"; shift ;;
    --check)
      probe="$(mktemp -d)"
      trap 'rm -rf "$probe"' EXIT
      echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
        >"$probe/probe.cpp"
      clang++ -fsanitize=fuzzer,address,undefined "$probe/probe.cpp" -o "$probe/probe" 2>/dev/null
      exit $? ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    all) names+=(bvh project audio assimp) ;;
    *) names+=("$1") ;;
  esac
  shift
done
((${#names[@]})) || { echo "run_fuzzer: name a harness (bvh, project, audio, assimp, all)" >&2; exit 2; }
if [[ ! -d "$shared/data" ]]; then
  echo "run_fuzzer: skipped: no shared data at $shared/data to seed from"
  exit 77
fi
shared="$(cd "$shared" && pwd)"

# Links the shared files ending in one of the extensions into $1; with max_bytes > 0 only files up to
# that size (libFuzzer cuts longer seeds at -max_len, which breaks a binary scene but not a text or
# an audio stream).
link_shared_seeds() {
  local dir="$1" max_bytes="$2"; shift 2
  local pattern=() ext size=()
  for ext in "$@"; do pattern+=(-o -iname "*.$ext"); done
  ((max_bytes > 0)) && size=(-size -"$((max_bytes + 1))"c)
  find "$shared/data" -type f \( "${pattern[@]:1}" \) "${size[@]}" -print0 |
    while IFS= read -r -d '' file; do
      ln -sf "$file" "$dir/$(echo "$file" | sha1sum | cut -c1-12)-$(basename "$file")"
    done
}

# Projects in the shape the editor saves, naming the shared takes and music (the parser does not
# open them; real paths keep the seeds close to the files users have).
write_project_seeds() {
  local dir="$1" i=0 take music
  music="$(find "$shared/data" -type f \( -iname '*.ogg' -o -iname '*.flac' \) | sort | head -1)"
  while IFS= read -r take; do
    i=$((i + 1))
    cat >"$dir/shared_take_$i.choros" <<JSON
{"format": "choros-project", "schema_version": 1,
 "takes": [{"path": "$take", "pinned_boundaries": [$((i * 7))]}],
 "segmentation": {"periods": $((i % 4)), "tolerance": 0.2, "free_start": $([[ $((i % 2)) == 0 ]] && echo true || echo false)},
 "synthesis": {"output_frames": $((i * 300)), "seed": $i},
 "music": {"path": "$music", "beats_per_pattern": 4}}
JSON
  done < <(find "$shared/data" -type f \( -iname '*.bvh' -o -iname '*.fbx' -o -iname '*.glb' \) | sort | head -8)
}

status=0
for name in "${names[@]}"; do
  repo_seeds=("$here/seeds/$name")
  case "$name" in
    bvh) max_len=65536; exts=(bvh); repo_seeds+=("$root/tests/io/corpus") ;;
    project) max_len=16384; exts=() ;;
    audio) max_len=65536; exts=(wav flac ogg oga mp3 opus aiff) ;;
    assimp) max_len=400000; exts=(glb gltf fbx dae) ;;
    *) echo "run_fuzzer: unknown harness '$name'" >&2; exit 2 ;;
  esac
  binary="$bin_dir/fuzz_$name"
  [[ -x "$binary" ]] || { echo "run_fuzzer: $binary is not built (cmake --build --preset fuzz)" >&2; exit 2; }

  seeds="$work/seeds/$name" corpus="$work/corpus/$name" crashes="$work/crashes" logs="$work/logs/$name"
  rm -rf "$seeds"
  ((fixed_seed)) && rm -rf "$corpus"
  mkdir -p "$seeds" "$corpus" "$crashes" "$logs"
  # Whole scenes only, and in the short run only the small ones: a 400 KB FBX take costs seconds
  # per execution in this build (coverage tracing of every Eigen call), against 0.2 s in Release.
  whole_seeds_only=0 timeout=10
  if [[ "$name" == assimp ]]; then
    whole_seeds_only=$((fixed_seed ? 200000 : 400000)) timeout=30
  fi
  ((${#exts[@]})) && link_shared_seeds "$seeds" "$whole_seeds_only" "${exts[@]}"
  [[ "$name" == project ]] && write_project_seeds "$seeds"

  options=(-max_total_time="$seconds" -max_len="$max_len" -timeout="$timeout" -rss_limit_mb=2560
           -artifact_prefix="$crashes/$name-" -print_final_stats=1)
  [[ -f "$here/$name.dict" ]] && options+=(-dict="$here/$name.dict")
  ((fixed_seed)) && options+=(-seed=1)
  ((jobs > 1)) && options+=(-jobs="$jobs" -workers="$jobs")
  symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
  log="$logs/run.log"
  echo "run_fuzzer: fuzz_$name for $seconds s (seeds: $(find -L "$seeds" "${repo_seeds[@]}" -type f 2>/dev/null | wc -l) files; log $log)"
  (cd "$logs" &&
    ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}" UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}" \
    LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}" \
    ASAN_SYMBOLIZER_PATH="${ASAN_SYMBOLIZER_PATH:-$([[ -x $symbolizer ]] && echo $symbolizer)}" \
      "$binary" "${options[@]}" "$corpus" "$seeds" "${repo_seeds[@]}" >"$log" 2>&1)
  rc=$?
  runs="$(grep -ho 'stat::number_of_executed_units: [0-9]*' "$log" "$logs"/fuzz-*.log 2>/dev/null |
          awk '{s += $2} END {print s + 0}')"
  # A timeout of the Assimp harness is replayed through the Release reader: this build traces
  # coverage through every Eigen call and runs some scenes 100x slower than Release (a 160 KB GLB:
  # 93 s here, 0.8 s in `choros-cli info`), so only an input Release cannot read in 20 s is a hang.
  if ((rc == 70)) && [[ "$name" == assimp ]] && grep -q 'ERROR: libFuzzer: timeout' "$log"; then
    slow="$(ls -t "$crashes/$name-timeout-"* 2>/dev/null | head -1)"
    cli=""
    for candidate in "${CHOROS_CLI:-}" "$root/build-ci/bin/choros-cli" "$root/build/bin/choros-cli"; do
      [[ -n "$candidate" && -x "$candidate" ]] && { cli="$candidate"; break; }
    done
    if [[ -n "$slow" && -n "$cli" ]]; then
      case "$(head -c 4 "$slow" | tr -d '\0')" in
        glTF) ext=glb ;;
        "{"*) ext=gltf ;;
        "<"*) ext=dae ;;
        *) ext=fbx ;;
      esac
      replay="$logs/replay.$ext"
      cp "$slow" "$replay"
      start=$SECONDS
      timeout 20 "$cli" info "$replay" >/dev/null 2>&1
      replay_rc=$?
      if ((replay_rc != 124)); then
        echo "run_fuzzer: fuzz_$name: $(basename "$slow") is slow only in the instrumented build (Release reads it in $((SECONDS - start)) s, exit $replay_rc); not a hang"
        rc=0
      fi
    fi
  fi
  if ((rc != 0)); then
    echo "run_fuzzer: fuzz_$name FAILED (exit $rc) after $runs executions; the input is in $crashes" |
      tee "$logs/summary.txt"
    grep -h -A40 -E '^==[0-9]+==ERROR|runtime error|fuzz invariant broken|deadly signal|ERROR: libFuzzer' \
      "$log" "$logs"/fuzz-*.log 2>/dev/null | head -80
    status=1
  else
    echo "run_fuzzer: fuzz_$name ok: $runs executions in $seconds s, corpus $(ls "$corpus" | wc -l) inputs, $(grep -ho 'cov: [0-9]*' "$log" | tail -1)" |
      tee "$logs/summary.txt"
  fi
done
exit "$status"
