#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/README.md) in build-fuzz/ with clang and runs them.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#
# SECONDS (default 30) is the run time of each target; TARGET is a name such as stage_xml or
# fuzz_stage_xml (default: every target). For each target the inputs in fuzz/regressions/<target>/
# are first replayed once each; then the target fuzzes its own scratch corpus,
# build-fuzz/corpus/<target>/, which starts as a copy of fuzz/corpus/<target>/ and
# fuzz/corpus-found/<target>/ plus the
# regressions that no longer crash, and keeps what the fuzzer adds between runs (the repository's
# corpus is never written). Crash, timeout, leak and out-of-memory inputs go to
# build-fuzz/crashes/<target>/, logs to build-fuzz/logs/. Prints, per target, the seconds run, the
# number of executions, whether it crashed and how many regressions still fail; exits 1 when any
# target crashed or any regression failed.
#
# Environment: HRT_JOBS build parallelism (default 2); CC / CXX override clang / clang++;
# HRT_FUZZ_KEEP_GOING=1 runs libFuzzer in fork mode (-fork=1 -ignore_crashes=1 ...), which records
# each crash and goes on fuzzing for the whole time instead of stopping at the first one
# (executions are then read from the last status line). HRT_FUZZ_RUNS=N stops each target after N
# executions (or SECONDS, whichever comes first): `HRT_FUZZ_RUNS=1000000 scripts/fuzz.sh 3600`
# is the issue-13 campaign.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=30
if [[ $# -gt 0 && $1 =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
all=(stage_xml skeleton_xml animation_xml drawing_animation_xml sprite_sheets_xml sprite_crop
     project_xml tbg_zip hrt_file png)
targets=()
for t in "$@"; do
  t=${t#fuzz_}
  if [[ " ${all[*]} " != *" $t "* ]]; then
    echo "fuzz.sh: unknown target '$t' (known: ${all[*]})" >&2
    exit 2
  fi
  targets+=("$t")
done
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")

# Longest input each target mutates: a little above its largest seed (the demo's files).
max_len() {
  case $1 in
    animation_xml) echo 131072 ;;                 # demo animation.xml is 126 KB
    project_xml | tbg_zip) echo 262144 ;;         # the whole demo export
    hrt_file) echo 65536 ;;                       # demo.hrt is 45 KB
    sprite_crop) echo 2048 ;;
    png) echo 16384 ;;
    *) echo 16384 ;;
  esac
}
dict() {
  case $1 in
    png) echo fuzz/png.dict ;;
    tbg_zip) echo fuzz/zip.dict ;;
    hrt_file) echo fuzz/hrt.dict ;;
    *) echo fuzz/xml.dict ;;
  esac
}

dir=build-fuzz
if [[ -f "$dir/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$dir/CMakeCache.txt"; then
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
fi
# Debug keeps assertions on; -O1 keeps the instrumented library fast enough.
cmake -S . -B "$dir" -G Ninja -DHRT_FUZZ=ON \
  -DCMAKE_C_COMPILER="${CC:-clang}" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-g -O1" "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
  -DHRT_BUILD_TESTS=OFF -DHRT_BUILD_BENCH=OFF >/dev/null
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$dir" --parallel "${HRT_JOBS:-2}" --target "${build_targets[@]}"
for t in "${build_targets[@]}"; do
  [[ -x $dir/$t ]] || { echo "fuzz.sh: the build made no $dir/$t (fuzz/CMakeLists.txt decides where targets go)" >&2; exit 1; }
done

mkdir -p "$dir/logs"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=0
summary=()
for t in "${targets[@]}"; do
  corpus="$dir/corpus/$t"
  crashes="$dir/crashes/$t"
  log="$dir/logs/$t.log"
  mkdir -p "$corpus" "$crashes"
  # Replay the regressions one by one (a fixed bug must stay fixed); seed the corpus with those that pass.
  regressions=0
  still_failing=0
  : >"$log.regressions"
  if [[ -d fuzz/regressions/$t ]]; then
    while IFS= read -r -d '' input; do
      regressions=$((regressions + 1))
      if "$dir/fuzz_$t" -runs=1 -timeout=10 -rss_limit_mb=2048 "$input" >>"$log.regressions" 2>&1; then
        cp -n "$input" "$corpus/"
      else
        still_failing=$((still_failing + 1))
        echo "fuzz.sh: regression still fails: $input (replay: $dir/fuzz_$t $input)" | tee -a "$log.regressions"
      fi
    done < <(find "fuzz/regressions/$t" -maxdepth 1 -type f -print0 | sort -z)
  fi
  for seeds in "fuzz/corpus/$t" "fuzz/corpus-found/$t"; do
    [[ -d $seeds ]] && find "$seeds" -maxdepth 1 -type f -exec cp -n {} "$corpus/" \;
  done
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$t")"
        -print_final_stats=1 -artifact_prefix="$crashes/")
  d=$(dict "$t")
  [[ -n $d ]] && args+=(-dict="$d")
  [[ -n ${HRT_FUZZ_RUNS:-} ]] && args+=(-runs="$HRT_FUZZ_RUNS")
  # Whole exports have many rare features: the entropic schedule's bookkeeping
  # (InputCorpus::UpdateFeatureFrequency) took 54% of project_xml's time, halving its speed.
  [[ $t == project_xml ]] && args+=(-entropic=0)
  [[ ${HRT_FUZZ_KEEP_GOING:-0} == 1 ]] && args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  before=$(find "$crashes" -type f | wc -l)
  touch "$log.start"
  echo "== fuzz_$t: ${seconds}s"
  start=$(date +%s)
  set +e
  "$dir/fuzz_$t" "${args[@]}" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  [[ -n $execs ]] || execs=$(sed -n 's/^#\([0-9][0-9]*\):* .*/\1/p' "$log" | tail -n 1)
  found=$(( $(find "$crashes" -type f | wc -l) - before ))
  if [[ $rc -eq 0 && $found -eq 0 ]]; then
    result="ok"
  else
    failed=1
    kinds=$(find "$crashes" -type f -newer "$log.start" -printf '%f\n' 2>/dev/null | sed 's/-.*//' | sort | uniq -c |
            awk '{printf "%s%s x%s", (NR > 1 ? ", " : ""), $2, $1}')
    result="CRASHED (exit $rc; $found new input(s) in $crashes/${kinds:+: $kinds}; log $log)"
    # The reproducers themselves, so that a CI log says what to replay: fuzz_<t> FILE.
    while IFS= read -r input; do
      echo "fuzz.sh: reproducer: $input (replay: $dir/fuzz_$t $input)"
    done < <(find "$crashes" -type f -newer "$log.start" | sort)
    tail -n 40 "$log" | sed 's/^/    /'
  fi
  if [[ $regressions -gt 0 ]]; then
    result+="; regressions failing: $still_failing/$regressions"
    [[ $still_failing -eq 0 ]] || failed=1
  fi
  summary+=("$(printf '%-28s %6ss %12s execs  %s' "fuzz_$t" "$elapsed" "${execs:-?}" "$result")")
  echo "${summary[-1]}"
done

echo
echo "target                       seconds   executions     result"
printf '%s\n' "${summary[@]}"
exit "$failed"
