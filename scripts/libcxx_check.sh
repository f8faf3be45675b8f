#!/usr/bin/env bash
# clang with libc++ (macOS's toolchain): configures build/libcxx with clang++ -stdlib=libc++,
# checks that the configure step chose Glass's portable lane type (libc++ 14's
# <experimental/simd> is declarations only), and compiles every source file of the library,
# with the headers they include, syntax only (-fsyntax-only: every template the library
# instantiates is instantiated). It links nothing: Debian's OpenImageIO is built against
# libstdc++, whose std::string libc++ cannot pass (macOS builds its own against libc++).
# Called by scripts/test.sh (step 7).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
werror="${GLASS_WERROR:-OFF}"
[ -n "$werror" ] || werror=OFF
[ "${CI:-}" = "true" ] && werror=ON  # as scripts/setup.sh's build: CI treats warnings as errors
start=$SECONDS
messages=$(cmake -S . -B build/libcxx -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-stdlib=libc++ \
                 -DCMAKE_BUILD_TYPE=Release -DGLASS_WERROR="$werror" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
                 -DGLASS_BUILD_TESTS=OFF -DGLASS_BUILD_EXAMPLES=OFF -DGLASS_BUILD_BENCHMARKS=OFF \
                 -DGLASS_BUILD_TOOLS=OFF -DGLASS_BUILD_COURSE=OFF)
grep -E "^-- Glass" <<<"$messages"
grep -q "lanes are Glass's portable type" <<<"$messages" ||
  { echo "libcxx_check: the configure step did not choose the portable lane type under libc++" >&2; exit 1; }
python3 - build/libcxx/compile_commands.json <<'EOF'
# Each of the library's compile commands, with -fsyntax-only for its output file, two at a time.
import concurrent.futures, json, shlex, subprocess, sys
commands = []
for entry in json.load(open(sys.argv[1])):
    args = shlex.split(entry["command"])
    if "CMakeFiles/glass.dir/" not in entry.get("output", " ".join(args)):
        continue
    i = args.index("-o")
    commands.append((entry["file"], args[:i] + args[i + 2:] + ["-fsyntax-only"], entry["directory"]))
def run(c):
    return c[0], subprocess.run(c[1], cwd=c[2], capture_output=True, text=True)
failed = 0
with concurrent.futures.ThreadPoolExecutor(2) as pool:
    for name, r in pool.map(run, commands):
        if r.returncode != 0 or r.stderr:
            print(f"libcxx_check: {name}:\n{r.stderr}", file=sys.stderr)
            failed += r.returncode != 0
print(f"libcxx_check: {len(commands) - failed} of {len(commands)} library files compile with clang and libc++")
sys.exit(1 if failed or not commands else 0)
EOF
echo "libcxx_check: $((SECONDS - start)) s"
