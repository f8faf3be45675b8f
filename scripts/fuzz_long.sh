#!/usr/bin/env bash
# The long fuzz run, outside CI (issue 20): every target for 10^6 executions (or at most
# FUZZ_LONG_SECONDS each, default 4 hours), then one line per target appended to the record in
# fuzz/README.md ("Long runs"): the date, the commit, executions, the time it took, executions
# per second, the coverage reached (libFuzzer's cov: edges and ft: features), the corpus size
# and the outcome. CI keeps scripts/fuzz.sh's short run (seed 1); this one lets libFuzzer pick a
# seed (FUZZ_SEED=N repeats one) so each long run explores afresh.
#   bash scripts/fuzz_long.sh [target...]      (default: obj gltf rasterizer)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

runs=${FUZZ_LONG_RUNS:-1000000}
seconds=${FUZZ_LONG_SECONDS:-14400}
targets=("$@")
((${#targets[@]})) || targets=(obj gltf rasterizer)

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
for t in "${targets[@]}"; do
  start=$(date +%s)
  if FUZZ_SEED=${FUZZ_SEED:-0} FUZZ_RUNS=$runs bash scripts/fuzz.sh "$seconds" "$t"; then outcome="no crash"; else outcome="CRASH (build/fuzz/crashes/$t/)"; fi
  took=$(($(date +%s) - start))
  log=build/fuzz/$t.log
  executed=$(grep -E "^stat::number_of_executed_units" "$log" | tail -n 1 | awk '{print $2}')
  per_second=$(grep -E "^stat::average_exec_per_sec" "$log" | tail -n 1 | awk '{print $2}')
  last=$(grep -E "^#[0-9]+" "$log" | tail -n 1)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")
  corpus=$(sed -nE 's/.* corp: ([0-9]+\/[0-9a-zA-Z]+).*/\1/p' <<<"$last")
  line="| $(date -u +%Y-%m-%d) | $commit | \`${t}_fuzzer\` | ${executed:-?} | ${took} s | ${per_second:-?} | ${cov:-?} | ${ft:-?} | ${corpus:-?} | $outcome |"
  echo "$line"
  echo "$line" >>build/fuzz/long_runs.txt
done
echo "fuzz_long: the lines above are in build/fuzz/long_runs.txt; add them to fuzz/README.md's \"Long runs\" table."
