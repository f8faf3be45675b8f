#!/usr/bin/env bash
# Builds the libFuzzer targets (in the "asan" preset's build, build/asan: clang, ASan + UBSan,
# the same build the sanitizer tests use, so the suite compiles the library once for both) and
# runs each for a bounded time: bash scripts/fuzz.sh [seconds per target, default 60] [target...]
# Targets: obj gltf rasterizer (default: all). Each starts from its committed seed corpus
# fuzz/corpus/<target>/ and the regressions fuzz/crashes/<target>/, read-only; what it
# discovers goes to build/fuzz/corpus/<target>/, so CI never grows the committed corpus.
# Exits non-zero when any target finds a crash, saying where the input is and how to keep it.
# FUZZ_RUNS=N also stops each target after N executions (scripts/fuzz_long.sh: 10^6 each).
# FUZZ_SEED=N is libFuzzer's random seed: 1 unless given, so the suite's run mutates the same
# inputs in the same order on every machine (how far it gets still depends on the CPU's speed);
# FUZZ_SEED=0 lets libFuzzer pick one (it prints "Seed: N"; give that back to repeat the run).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(obj gltf rasterizer)

packages=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "fuzz: installing ${missing[*]}"
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset asan >/dev/null
cmake --build --preset asan --target "${targets[@]/%/_fuzzer}"

# The loader targets write each input to a scratch file (under temp_directory_path()): in
# memory that is three times faster than on disk.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi

failed=()
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t
  artifacts=build/fuzz/crashes/$t
  rm -rf "$artifacts"  # only this run's crashes are reported
  mkdir -p "$work" "$artifacts" "fuzz/crashes/$t"
  dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  runs=()
  [ -n "${FUZZ_RUNS:-}" ] && runs=(-runs="$FUZZ_RUNS")
  echo "fuzz: $t for ${seconds}s${FUZZ_RUNS:+ or $FUZZ_RUNS executions}"
  start=$(date +%s)
  # The first corpus directory is where libFuzzer writes new inputs: the scratch one.
  # Leaks count, except inside OpenImageIO (fuzz/lsan.supp says why).
  if ! UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0" \
      "build/asan/fuzz/${t}_fuzzer" "$work" "fuzz/corpus/$t" "fuzz/crashes/$t" "${dict[@]}" \
      -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" "${runs[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" 2>"build/fuzz/$t.log"; then
    failed+=("$t")
    grep -E "ERROR|what\(\)|GLASS_DCHECK|runtime error|SUMMARY|Test unit written" "build/fuzz/$t.log" | head -n 8 || true
  fi
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec)|DONE" "build/fuzz/$t.log" | tail -n 3 || true
  echo "fuzz: $t took $(($(date +%s) - start)) s"
done

if ((${#failed[@]})); then
  echo
  echo "fuzz: FOUND CRASHES in: ${failed[*]} (full logs: build/fuzz/<target>.log)"
  for t in "${failed[@]}"; do
    for f in build/fuzz/crashes/"$t"/*; do
      [ -f "$f" ] || continue
      echo "  $f"
      echo "    replay:           build/asan/fuzz/${t}_fuzzer $f"
      echo "    keep as a test:   cp $f fuzz/crashes/$t/<what-it-is>  (tests/fuzz_regression_test replays it)"
    done
  done
  exit 1
fi
echo "fuzz: no crashes"
