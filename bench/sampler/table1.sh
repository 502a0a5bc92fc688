#!/usr/bin/env bash
# The paper's Table I and Fig. 8 with slsample (docs/sampler.md, "Benchmark"):
#   - time per sample of the five paper shaders (screen, wood, bluemarble, bumpmap,
#     eroded) at RES x RES (default 512) in point mode (one point sample per
#     cell), IA, AA (the default mixed policy) and AA bounded (aab), measured in one
#     run; the ratios IA/point and AA/point
#     (the paper's Table I "Time" ratio is AA/point: 7.32, 10.38, 9.36, 5.43, 10.27);
#   - thread scaling: every run with --threads 1 and --threads 2 (speed-up =
#     seconds(1) / seconds(2));
#   - the adaptive sample count of wood in AA at tolerance 5 %, depth 8, 256x256
#     (the paper's Fig. 8: 19512 of 65536 samples, 29.8 %).
# Writes out/bench/table1.txt, out/bench/shares.txt (share of pixels under 5 % / 1 %
# per shader and mode beside the paper's) and the per-run JSON next to them. A range mode slc
# cannot compile yet is reported as "unsupported".
# Usage: bench/sampler/table1.sh [--res N]   (SLC_BUILD_DIR: binaries, default build;
# SLC_BENCH_OUT: output directory, default out/bench)
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${SLC_BUILD_DIR:-build}
slsample=$build/bin/slsample
res=512
[ "${1:-}" = "--res" ] && res=$2
out=${SLC_BENCH_OUT:-out/bench}
mkdir -p "$out"
export SLC_CACHE_DIR=${SLC_CACHE_DIR:-$PWD/out/cache}
rows=$out/runs.tsv
: >"$rows"
run() { # name mode threads extra-args...  (mode aab: AA with --aa-policy=bounded)
  local name=$1 mode=$2 threads=$3; shift 3
  local prefix=$out/$name-$mode-t$threads arith=$mode
  [ "$mode" = aab ] && { arith=aa; set -- --aa-policy=bounded "$@"; }
  case " $* " in *" --adaptive "*) prefix=$prefix-adaptive ;; esac
  if "$slsample" examples/$name.sl -I examples/include --mode=$arith --threads "$threads" \
       --quiet -o "$prefix" "$@" >"$prefix.log" 2>&1; then
    printf '%s\t%s\t%s\t%s\n' "$name" "$mode" "$threads" "$prefix-stats.json" >>"$rows"
  elif grep -qE 'not implemented|mode implementation' "$prefix.log"; then
    printf '%s\t%s\t%s\tunsupported\n' "$name" "$mode" "$threads" >>"$rows"
  else
    printf '%s\t%s\t%s\tFAILED\n' "$name" "$mode" "$threads" >>"$rows"
    tail -3 "$prefix.log" >&2
  fi
}
for name in screen wood bluemarble bumpmap eroded; do
  for mode in point ia aa aab; do
    for t in 1 2; do run $name $mode $t --res "$res"; done
  done
done
run wood aa 2 --res 256 --adaptive --tol 0.05 --max-depth 8
python3 - "$rows" "$res" <<'PY' | tee "$out/table1.txt"
import json, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1]) if l.strip()]
res = sys.argv[2]
adaptive = rows.pop()
t = {}
for name, mode, th, what in rows:
    t[(name, mode, th)] = json.load(open(what)) if what.endswith('.json') else what
paper = {'screen': 7.32, 'wood': 10.38, 'bluemarble': 9.36, 'bumpmap': 5.43, 'eroded': 10.27}
print('time per sample at %sx%s, 1 thread (2 threads in brackets: speed-up)' % (res, res))
print('aa = the default mixed policy, aab = --aa-policy=bounded')
print('%-11s %-20s %-20s %-20s %-20s %8s %8s %8s %8s' % ('shader', 'point', 'ia', 'aa', 'aab',
                                                'ia/pt', 'aa/pt', 'aab/pt', 'paper'))
for name in paper:
    cells, secs = [], {}
    for mode in ('point', 'ia', 'aa', 'aab'):
        a, b = t.get((name, mode, '1')), t.get((name, mode, '2'))
        if isinstance(a, dict) and isinstance(b, dict):
            secs[mode] = a['seconds_per_sample']
            cells.append('%.3g s (x%.2f)' % (a['seconds_per_sample'],
                                               a['seconds'] / b['seconds']))
        else:
            cells.append(a if isinstance(a, str) else str(b))
    r = lambda m: '%8.2f' % (secs[m] / secs['point']) if m in secs and 'point' in secs else '%8s' % '-'
    print('%-11s %-20s %-20s %-20s %-20s %s %s %s %8.2f' % (name, *cells, r('ia'), r('aa'),
                                                      r('aab'), paper[name]))
name, mode, th, what = adaptive
print('load average at the end: %s (timings are wall-clock; a loaded machine '
      'distorts them, the thread speed-up most)' % open('/proc/loadavg').read().split()[0])
if what.endswith('.json'):
    d = json.load(open(what))
    print('wood aa adaptive, tol 5 %%, depth 8, 256x256: %d samples of %d (%.1f %%); '
          'paper: 19512 of 65536 (29.8 %%)' % (d['samples_evaluated'],
          d['full_resolution_samples'], 100 * d['sample_share']))
else:
    print('wood aa adaptive: %s' % what)
PY
python3 - "$rows" <<'PY' | tee "$out/shares.txt"
import json, sys
paper = {'screen': (91, 90), 'wood': (98, 93), 'bluemarble': (81, 59), 'bumpmap': (98, 94),
         'eroded': (77, 53)}
runs = {(n, m): w for n, m, t, w in (l.rstrip('\n').split('\t') for l in open(sys.argv[1]))
        if t == '1' and w.endswith('.json') and 'adaptive' not in w}
print('| shader | IA < 5 % | IA < 1 % | AA < 5 % | AA < 1 % | AA bounded < 5 % | '
      'AA bounded < 1 % | AA unbounded pixels | AA loop-cap hits | paper AA < 5 % / < 1 % |')
print('|---|---|---|---|---|---|---|---|---|---|')
for n, (p5, p1) in paper.items():
    cells = []
    for m in ('ia', 'aa', 'aab'):
        if (n, m) not in runs:
            cells += ['-', '-']
            continue
        e = json.load(open(runs[(n, m)]))['error']
        cells += ['%.1f' % (100 * e['share_below_5_percent']),
                  '%.1f' % (100 * e['share_below_1_percent'])]
    d = json.load(open(runs[(n, 'aa')])) if (n, 'aa') in runs else None
    print('| %s | %s | %s | %s | %s | %s | %s | %s | %s | %d / %d |' % (
        n, *cells, d['error']['unbounded_pixels'] if d else '-',
        d['loop_cap_hits'] if d else '-', p5, p1))
PY
