#!/usr/bin/env bash
# The main job's work after the build (README.md, scripts/main.sh):
#   1. compile check: slc -fsyntax-only on every example (examples/*.sl and
#      examples/*/*.sl); one line per shader;
#   2. bake every SURFACE example of examples/*.sl, and plastic under every
#      DISPLACEMENT example (plastic+<name>, --displacement), on the default sphere with
#      slsample in point, IA and AA mode (128x128 by default, --res N for NxN,
#      --full for 512x512), writing images and statistics to out/bake/<shader>-<mode>*;
#   3. a summary table: shader, mode, share of pixels with error < 5 % and < 1 %,
#      max error, time per sample, and the IA/point and AA/point time ratios
#      (measured in this run, same machine and thread count).
# A range mode that slc reports as not implemented is shown as "unsupported" and
# is not a failure (it is the compiler's coverage); every other error is.
# Exit status 1 if any compile check or bake failed.
# Options: --res N, --full, --no-bake (compile check only), --threads N.
# Environment: SLC_BUILD_DIR (default build) for the binaries.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${SLC_BUILD_DIR:-build}
slc=$build/bin/slc
slsample=$build/bin/slsample
res=128; bake=1; threads=0
while [ $# -gt 0 ]; do
  case "$1" in
    --res) res=$2; shift ;;
    --full) res=512 ;;
    --no-bake) bake=0 ;;
    --threads) threads=$2; shift ;;
    *) echo "run-examples.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
out=out/examples
mkdir -p "$out"
pass=0; fail=0
printf '%-32s %-8s %s\n' "shader" "result" "diagnostics"
for f in examples/*.sl examples/*/*.sl; do
  [ -f "$f" ] || continue
  name=${f#examples/}; log="$out/${name//\//_}.log"
  if "$slc" -fsyntax-only -I examples/include "$f" >"$log" 2>&1; then
    result=ok; pass=$((pass + 1))
  else
    result=FAILED; fail=$((fail + 1))
  fi
  printf '%-32s %-8s %s\n' "$name" "$result" "$(grep -c -E 'error:|warning:' "$log")"
done
echo
echo "examples: $pass passed, $fail failed (logs in $out/)"
[ "$bake" -eq 1 ] || { [ "$fail" -eq 0 ]; exit; }

bakedir=out/bake
mkdir -p "$bakedir"
export SLC_CACHE_DIR=${SLC_CACHE_DIR:-$PWD/out/cache}
bakefail=0; unsupported=0; rows=$bakedir/summary.tsv
: >"$rows"
echo
echo "baking surface examples (and plastic under each displacement example) at ${res}x${res} (point, ia, aa) into $bakedir/"
# Surfaces alone, and each displacement example under plastic (name
# plastic+<displacement>, slsample --displacement).
jobs=()
for f in examples/*.sl; do
  if grep -qE '^[[:space:]]*surface[[:space:]]' "$f"; then
    jobs+=("$(basename "$f" .sl)|$f|")
  elif grep -qE '^[[:space:]]*displacement[[:space:]]' "$f"; then
    jobs+=("plastic+$(basename "$f" .sl)|examples/plastic.sl|$f")
  fi
done
for job in "${jobs[@]}"; do
  IFS='|' read -r name f disp <<<"$job"
  extra=()
  [ -n "$disp" ] && extra=(--displacement "$disp")
  for mode in point ia aa; do
    prefix=$bakedir/$name-$mode; log=$prefix.log
    if "$slsample" "$f" "${extra[@]}" -I examples/include --mode=$mode --res "$res" \
         --threads "$threads" --quiet -o "$prefix" >"$log" 2>&1; then
      printf '%s\t%s\t%s\n' "$name" "$mode" "$prefix-stats.json" >>"$rows"
    elif grep -qE 'not implemented|mode implementation' "$log"; then
      printf '%s\t%s\tunsupported\n' "$name" "$mode" >>"$rows"
      unsupported=$((unsupported + 1))
    else
      printf '%s\t%s\tFAILED\n' "$name" "$mode" >>"$rows"
      bakefail=$((bakefail + 1))
      echo "FAILED: $f --mode=$mode (see $log):"; tail -3 "$log"
    fi
  done
done
python3 - "$rows" <<'PY' | tee "$bakedir/summary.txt"
import json, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1]) if l.strip()]
stats, point_t = {}, {}
for name, mode, what in rows:
    if what.endswith('.json'):
        d = json.load(open(what))
        stats[(name, mode)] = d
        if mode == 'point':
            point_t[name] = d['seconds_per_sample']
print('%-18s %-6s %8s %8s %10s %12s %9s' % ('shader', 'mode', '<5 %', '<1 %', 'max err',
                                          's/sample', '/point'))
for name, mode, what in rows:
    d = stats.get((name, mode))
    if d is None:
        print('%-18s %-6s %s' % (name, mode, what))
        continue
    e = d['error']
    t = d['seconds_per_sample']
    ratio = '%9.2f' % (t / point_t[name]) if name in point_t and point_t[name] > 0 else '%9s' % '-'
    mx = e['max'] if isinstance(e['max'], str) else '%.4g' % e['max']
    print('%-18s %-6s %7.1f%% %7.1f%% %10s %12.3g %s' % (
        name, mode, 100 * e['share_below_5_percent'], 100 * e['share_below_1_percent'],
        mx, t, ratio))
PY
echo
echo "bakes: $bakefail failed, $unsupported unsupported by slc (statistics in $bakedir/)"
[ "$fail" -eq 0 ] && [ "$bakefail" -eq 0 ]
