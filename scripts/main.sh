#!/usr/bin/env bash
# Sets everything up and runs the main job on the embedded defaults: a short tour of the model
# (a simulated walk that freezes, the bifurcation diagram's data, the proofs), outputs in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
B=build/bin
echo "== one map step at tau_l=5, tau_r=35, phi=-pi/2, w=-0.42"
$B/fog step --tau-l 5 --tau-r 35 --phi -pi/2 --w -0.42
echo "== a walk that freezes (Fig. 7 parameters: tau_l=2, tau_r=11, w0=-1)"
$B/fog orbit --tau-l 2 --tau-r 11 --w0 -1 --steps 100 > out/orbit_fig7.csv
grep '^# end' out/orbit_fig7.csv; tail -n 3 out/orbit_fig7.csv
