#!/usr/bin/env bash
# Sets everything up and runs the main job on the embedded defaults (outputs in out/):
#   1. a short tour: one map step, a walk that freezes (Fig. 7 reading);
#   2. the default proof: period-3 orbit and chaos at tau_l = 5, tau_r = 35, phi = -pi/2,
#      certificates re-verified by check-certificate (same code, MPFI) and by the independent
#      checker fog-check (FLINT/Arb, its own model and algorithms: checker/);
#   3. paper/make_all.sh: every experiment and proof at the paper's parameters, every figure,
#      and the reproduction report out/REPORT.md.
# FOG_MAIN_QUICK=1 uses the small CI grids in step 3.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out/certificates
B=build/bin
echo "== one map step at tau_l=5, tau_r=35, phi=-pi/2, w=-0.42"
$B/fog step --tau-l 5 --tau-r 35 --phi -pi/2 --w -0.42
echo "== a walk that freezes (Fig. 7: tau_l=2, tau_r=11, omega0=-1; global clock, Eq. 38 reset)"
$B/fog simulate --model ip --clock global --reset-factor strike_angle --tau-l 2 --tau-r 11 \
   --theta0 0.1 --omega0 -1 --t-end 25 --json > out/walk_fig7.json
/usr/bin/python3 -c "import json;d=json.load(open('out/walk_fig7.json'));print('end:',d.get('end'),' walking time (last heel strike):',d.get('walking_time'),'s')"
echo "== default proof: period-3 orbit and chaos"
$B/prove-default --out out/certificates
for c in out/certificates/periodic-orbit-p3.json out/certificates/horseshoe.json; do
  $B/check-certificate "$c"   # same-code re-run (MPFI)
  $B/fog-check "$c"           # the independent checker (FLINT/Arb, checker/)
done
echo "== every figure, proof and the report (paper/make_all.sh)"
if [ "${FOG_MAIN_QUICK:-0}" = "1" ]; then
  bash paper/make_all.sh --out out --bin "$B" --quick
else
  bash paper/make_all.sh --out out --bin "$B"
fi
echo "== done: report in out/REPORT.md, figures in out/figures/, certificates in out/certificates/"
