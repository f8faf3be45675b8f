#!/usr/bin/env bash
# "What a scene does not use costs nothing", timed side by side in one run: glass::render()'s
# compile-time variant against a hand-written shader without the feature, and against the
# lecture's runtime-flag shader. Prints the median times and their ratios.
#   bash scripts/zero_cost_benchmark.sh [repetitions]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --build --preset release --target glass_benchmarks >/dev/null
json=$(mktemp)
trap 'rm -f "$json"' EXIT
build/release/benchmarks/glass_benchmarks --benchmark_filter=ZeroCost --benchmark_repetitions="${1:-9}" \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_format=json >"$json"
python3 - "$json" <<'PY'
import json, sys
runs = {b["run_name"].split("/")[0].replace("BM_ZeroCost_", ""): b["real_time"]
        for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
base = runs["HandWritten"]
print(f"{'median of runs, random interleaving':40s} {'ms':>8s} {'/ HandWritten':>14s}")
for name, t in runs.items():
    print(f"{name:40s} {t:8.2f} {t / base:14.3f}")
PY
