#!/usr/bin/env bash
# compare-compile-time.sh [BASE_REV] [ROUNDS]: slc's in-process compile time of
# every example in point, ia and aa (bench/compile), at BASE_REV (default: the
# merge base with origin/main, else HEAD~1) and at the working tree, measured side
# by side: the two bench_compile binaries run alternately ROUNDS times (default 3)
# on the same machine, and the table gives, per benchmark, the median CPU time of
# each and their ratio (working tree / base), then the geometric mean of the
# ratios. Only ratios mean something on a shared machine.
#
# The base is built in a temporary git worktree from the working tree's
# bench/compile/CompileBench.cpp (so both time the same thing), in Release-with-
# assertions like the default preset. Needs the packages of scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BASE=${1:-$(git merge-base HEAD origin/main 2>/dev/null || git rev-parse HEAD~1)}
ROUNDS=${2:-3}
BUILD=${BUILD:-$ROOT/build}
WORK=$(mktemp -d /tmp/slc-compile-time.XXXXXX)
trap 'git -C "$ROOT" worktree remove --force "$WORK/base" >/dev/null 2>&1 || true; rm -rf "$WORK"' EXIT

echo "base $(git rev-parse --short "$BASE"), working tree on $(git rev-parse --short HEAD)"
git worktree add --detach -q "$WORK/base" "$BASE"
cp bench/compile/CompileBench.cpp "$WORK/base/bench/compile/CompileBench.cpp"
cmake -S "$WORK/base" -B "$WORK/base/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-19 -DCMAKE_CXX_COMPILER=clang++-19 >/dev/null
ninja -C "$WORK/base/build" bench_compile >/dev/null
ninja -C "$BUILD" bench_compile >/dev/null

for R in $(seq 1 "$ROUNDS"); do
  for Side in base new; do
    if [ $Side = base ]; then Bin=$WORK/base/build/bin/bench_compile; else Bin=$BUILD/bin/bench_compile; fi
    "$Bin" --benchmark_format=json --benchmark_min_time=0.2 >"$WORK/$Side.$R.json" 2>/dev/null
  done
done

python3 - "$WORK" "$ROUNDS" <<'EOF'
import json, math, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
def times(side):
    t = {}
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{work}/{side}.{r}.json"))["benchmarks"]:
            if "error_occurred" not in b:
                t.setdefault(b["name"], []).append(b["cpu_time"])
    return {k: statistics.median(v) for k, v in t.items()}
base, new = times("base"), times("new")
names = [n for n in new if n in base]
print(f"{'benchmark':32} {'base ms':>9} {'new ms':>9} {'new/base':>9}")
logs = []
for n in names:
    r = new[n] / base[n]
    logs.append(math.log(r))
    print(f"{n:32} {base[n]:9.3f} {new[n]:9.3f} {r:9.3f}")
for n in sorted(set(base) ^ set(new)):
    print(f"{n:32} only in {'base' if n in base else 'new'}")
print(f"geometric mean of new/base over {len(names)} benchmarks: {math.exp(sum(logs) / len(logs)):.3f}")
EOF
