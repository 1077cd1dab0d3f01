#!/usr/bin/env bash
# Runs bench_dynamics (Google Benchmark) and the scipy baseline on the same slice of the Fig. 9
# grid (8 phi values x 500 iterations) and prints the CPU-time ratio, plus the full-diagram time.
# Usage: bash bench/run_dynamics_bench.sh <bin-dir>      (e.g. build/bin)
set -eu
BIN="${1:-build/bin}"
HERE="$(cd "$(dirname "$0")" && pwd)"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
"$BIN/bench_dynamics" --benchmark_format=json --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  > "$T/cpp.json"
/usr/bin/python3 "$HERE/baseline_scipy.py" > "$T/py.json"
/usr/bin/python3 - "$T/cpp.json" "$T/py.json" <<'PY'
import json, sys
cpp = json.load(open(sys.argv[1]))
py = json.load(open(sys.argv[2]))
def get(name, field='cpu_time'):
    for b in cpp['benchmarks']:
        if b['name'] == name + '_median' or b.get('run_name') == name and b.get('aggregate_name') == 'median':
            unit = {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[b.get('time_unit', 'ns')]
            return b[field] * unit
    raise SystemExit('benchmark %s not found' % name)
s_cpp = get('BM_Fig9Slice')
s_py = py['cpu_seconds']
print('slice (8 phi values x 500 iterations, %d map steps in scipy):' % py['steps'])
print('  C++ fog (tabulated stepper, 1 thread): %.4f s CPU' % s_cpp)
print('  scipy solve_ivp + events (rtol %g):  %.3f s CPU' % (py['rtol'], s_py))
print('  ratio scipy / fog: %.0fx' % (s_py / s_cpp))
full1 = get('BM_Fig9Full/1/process_time/real_time', 'real_time')
fullc = get('BM_Fig9Full/1/process_time/real_time', 'cpu_time')
fullN = get('BM_Fig9Full/0/process_time/real_time', 'real_time')
fullNc = get('BM_Fig9Full/0/process_time/real_time', 'cpu_time')
print('full Fig. 9 diagram (2000 x 500, CSV rows): 1 thread %.3f s wall / %.3f s CPU; all cores %.3f s wall / %.3f s CPU total'
      % (full1, fullc, fullN, fullNc))
print('  scipy extrapolated to the full grid: %.0f s CPU' % (s_py * 2000 / py['values']))
st = get('BM_StepTabulated')
sr = get('BM_StepReference')
print('one map step: tabulated %.0f ns, fog::step %.0f ns' % (st * 1e9, sr * 1e9))
PY
