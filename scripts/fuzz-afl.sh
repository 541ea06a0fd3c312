#!/usr/bin/env bash
# Fuzzes the binary readers with AFL++ (Debian's afl++), the second engine beside libFuzzer
# (scripts/fuzz.sh, fuzz/README.md): the same fuzz targets, built in build-afl/ with
# afl-clang-fast++, whose -fsanitize=fuzzer links AFL++'s driver for LLVMFuzzerTestOneInput.
#
#   scripts/fuzz-afl.sh [SECONDS] [TARGET...]
#
# SECONDS (default 30) is the run time of each target; TARGET is hrt_file or tbg_zip (default:
# both: the .hrt and the ZIP readers, where a second engine's other mutations pay most). Each
# target starts from fuzz/corpus/<target>/ plus fuzz/regressions/<target>/ and keeps its queue in
# build-afl/out/<target>/ between runs (resumed, never written back to the repository). Crashes
# and hangs are copied to build-afl/crashes/<target>/. Prints, per target, the seconds run, the
# executions and the result; exits 1 when any target crashed or hung.
#
# Environment: HRT_JOBS build parallelism (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=30
if [[ $# -gt 0 && $1 =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
all=(hrt_file tbg_zip)
targets=()
for t in "$@"; do
  t=${t#fuzz_}
  if [[ " ${all[*]} " != *" $t "* ]]; then
    echo "fuzz-afl.sh: unknown target '$t' (known: ${all[*]})" >&2
    exit 2
  fi
  targets+=("$t")
done
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")
command -v afl-fuzz >/dev/null && command -v afl-clang-fast++ >/dev/null ||
  { echo "fuzz-afl.sh: afl++ is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }

dict() {
  case $1 in
    tbg_zip) echo fuzz/zip.dict ;;
    hrt_file) echo fuzz/hrt.dict ;;
  esac
}

dir=build-afl
# The same instrumented build as build-fuzz/ (ASan + UBSan, -O1), with AFL++'s compilers.
export AFL_QUIET=1
cmake -S . -B "$dir" -G Ninja -DHRT_FUZZ=ON \
  -DCMAKE_C_COMPILER=afl-clang-fast -DCMAKE_CXX_COMPILER=afl-clang-fast++ \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-g -O1" "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
  -DHRT_BUILD_TESTS=OFF -DHRT_BUILD_BENCH=OFF >/dev/null
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$dir" --parallel "${HRT_JOBS:-2}" --target "${build_targets[@]}"
for t in "${build_targets[@]}"; do
  [[ -x $dir/$t ]] || { echo "fuzz-afl.sh: the build made no $dir/$t (fuzz/CMakeLists.txt decides where targets go)" >&2; exit 1; }
done

# afl-fuzz refuses to start on a machine that pipes core dumps to a program or scales its CPU
# frequency unless told that this is known; neither changes what it finds.
export AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_NO_UI=1 AFL_NO_AFFINITY=1
export AFL_AUTORESUME=1   # an existing build-afl/out/<target>/ is resumed (the -i seeds then only start new ones)
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}:abort_on_error=1:symbolize=0"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}:abort_on_error=1"
failed=0
summary=()
for t in "${targets[@]}"; do
  out="$dir/out/$t"
  crashes="$dir/crashes/$t"
  log="$dir/logs/$t.log"
  mkdir -p "$crashes" "$dir/logs" "$dir/out"
  seeds="$dir/seeds/$t"
  mkdir -p "$seeds"
  find "fuzz/corpus/$t" -maxdepth 1 -type f -exec cp -n {} "$seeds/" \;
  [[ -d fuzz/regressions/$t ]] && find "fuzz/regressions/$t" -maxdepth 1 -type f -exec cp -n {} "$seeds/" \;
  args=(-V "$seconds" -t 10000 -m none -i "$seeds" -o "$out" -x "$(dict "$t")")
  touch "$log.start"
  # execs_done counts on across resumed runs: this run's executions are the difference.
  execs_before=$(sed -n 's/^execs_done *: *//p' "$out/default/fuzzer_stats" 2>/dev/null || true)
  echo "== afl fuzz_$t: ${seconds}s"
  start=$(date +%s)
  set +e
  afl-fuzz "${args[@]}" -- "$dir/fuzz_$t" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^execs_done *: *//p' "$out/default/fuzzer_stats" 2>/dev/null || true)
  [[ -n $execs ]] && execs=$((execs - ${execs_before:-0}))
  found=0
  for kind in crashes hangs; do
    while IFS= read -r -d '' input; do
      cp -n "$input" "$crashes/$kind-$(basename "$input")"
      echo "fuzz-afl.sh: reproducer: $crashes/$kind-$(basename "$input") (replay: $dir/fuzz_$t FILE)"
      found=$((found + 1))
    done < <(find "$out/default/$kind" -maxdepth 1 -type f -name 'id:*' -newer "$log.start" -print0 2>/dev/null |
             sort -z)
  done
  if [[ $rc -eq 0 && $found -eq 0 && -n $execs ]]; then
    result="ok"
  else
    failed=1
    result="FAILED (exit $rc; $found crash/hang input(s) in $crashes/; log $log)"
    tail -n 20 "$log" | sed 's/^/    /'
  fi
  summary+=("$(printf '%-28s %6ss %12s execs  %s' "afl fuzz_$t" "$elapsed" "${execs:-?}" "$result")")
  echo "${summary[-1]}"
done

echo
echo "target                       seconds   executions     result"
printf '%s\n' "${summary[@]}"
exit "$failed"
