#!/usr/bin/env bash
# make_all.sh -- regenerate every experiment, proof and figure of the reproduction report.
#
#   bash paper/make_all.sh [--out DIR] [--bin DIR] [--quick] [--strict] [--publish]
#
#   --out DIR   output directory (default: out)
#   --bin DIR   directory of the built toolkit (default: build/bin of this checkout)
#   --quick     smaller grids (CI; a few minutes on 2 cores)
#   --strict    a missing or failing proof is an error (default: reported as "not available" /
#               "not proven" in DIR/status.csv and in the report)
#   --publish   also copy the report and its PNGs into paper/report/ (make_report.py --publish)
#
# Every experiment runs at the paper's parameters (docs/MODEL.md defaults, m = 70 kg); sensitivity runs
# vary m and the readings. Deterministic: no random numbers, outputs do not depend on --threads.
# Progress goes to stdout; each step's output to DIR/logs/<step>.log. A failing experiment or plot
# stops the script with the step name and the end of its log. Ends with paper/make_report.py.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
OUT=out
BIN="$ROOT/build/bin"
QUICK=0
STRICT=0
PUBLISH=0
PY=/usr/bin/python3
export PYTHONDONTWRITEBYTECODE=1
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=${2:?--out needs a directory}; shift 2 ;;
    --bin) BIN=${2:?--bin needs a directory}; shift 2 ;;
    --quick) QUICK=1; shift ;;
    --strict) STRICT=1; shift ;;
    --publish) PUBLISH=1; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "make_all.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$PY" ] || { echo "make_all.sh: $PY not found (Debian python3 with matplotlib is required)" >&2; exit 2; }
BIN=$(cd "$BIN" 2>/dev/null && pwd) || { echo "make_all.sh: --bin directory not found" >&2; exit 2; }
for exe in fog fig05_biped fig06_biped_landscapes fig07_ip fig08_ip_landscapes fig09_bifurcation \
           fig10_12_maps fig13_curves fig14_period3 table1_effects; do
  [ -x "$BIN/$exe" ] || { echo "make_all.sh: $BIN/$exe is missing: build it first (cmake --build <dir> --target $exe)" >&2; exit 2; }
done
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
case "$OUT" in
  /|"$HOME"|"$ROOT") echo "make_all.sh: refusing to write into $OUT: give a dedicated --out directory" >&2; exit 2 ;;
esac
# the subdirectories this script owns are regenerated from scratch (no stale certificates or figures)
rm -rf "$OUT/logs" "$OUT/figures" "$OUT/certificates" "$OUT/sens"
mkdir -p "$OUT/logs" "$OUT/figures" "$OUT/certificates" "$OUT/sens"
STATUS="$OUT/status.csv"
echo "step,kind,status,exit_code,seconds" > "$STATUS"
T_START=$(date +%s)
if [ $QUICK -eq 1 ]; then MODE=quick; else MODE=full; fi
echo "[make_all] mode $MODE, bin $BIN, out $OUT"
{
  echo "mode = $MODE"
  echo "bin = $BIN"
  echo "started_utc = $(date -u +%Y-%m-%dT%H:%M:%SZ)"
} > "$OUT/run_info.txt"

# run <kind> <name> <command...>: experiment/plot/sens steps must succeed.
run() {
  local kind=$1 name=$2
  shift 2
  local t0 rc
  t0=$(date +%s.%N)
  printf '[make_all] %-8s %-34s ' "$kind" "$name"
  set +e
  "$@" > "$OUT/logs/$name.log" 2>&1
  rc=$?
  set -e
  local dt
  dt=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}')
  if [ $rc -ne 0 ]; then
    echo "FAILED (exit $rc, ${dt} s)"
    echo "$name,$kind,failed,$rc,$dt" >> "$STATUS"
    echo "make_all.sh: step '$name' failed with exit code $rc: $*" >&2
    echo "---- last lines of $OUT/logs/$name.log ----" >&2
    tail -n 20 "$OUT/logs/$name.log" >&2
    exit 1
  fi
  echo "ok (${dt} s)"
  echo "$name,$kind,ok,0,$dt" >> "$STATUS"
}

# proof <name> <exe> <args...>: absent -> "not available", exit 1 -> "not proven" (errors only
# with --strict); any other exit code -> "failed" (an error with --strict, reported otherwise).
proof() {
  local name=$1 exe=$2
  shift 2
  printf '[make_all] %-8s %-34s ' proof "$name"
  if [ ! -x "$BIN/$exe" ]; then
    echo "not available ($exe not built)"
    echo "$name,proof,not_available,,0" >> "$STATUS"
    if [ $STRICT -eq 1 ]; then echo "make_all.sh: --strict: proof binary $BIN/$exe is missing" >&2; exit 1; fi
    return 0
  fi
  local t0 rc dt st
  t0=$(date +%s.%N)
  set +e
  "$BIN/$exe" "$@" > "$OUT/logs/$name.log" 2>&1
  rc=$?
  set -e
  dt=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b-a}')
  case $rc in 0) st=proven ;; 1) st=not_proven ;; *) st=failed ;; esac
  echo "$st (exit $rc, ${dt} s)"
  echo "$name,proof,$st,$rc,$dt" >> "$STATUS"
  if [ $rc -ne 0 ] && [ $STRICT -eq 1 ]; then
    echo "make_all.sh: --strict: proof '$name' exited $rc; log $OUT/logs/$name.log" >&2
    tail -n 20 "$OUT/logs/$name.log" >&2
    exit 1
  fi
  return 0
}


# ------------------------------------------------------------------ grids
if [ $QUICK -eq 1 ]; then
  N_TL=31; N_TR=41; F9_STEPS=600; F10_W=401; F14=41; T1=9
  SENS_BIF=321; SENS_W=251; HS_PHIS=$(seq -2.2 0.1 -0.6); CASCADE=(--levels 3 --no-chaos)
  CERT_H=0.025; CERT_PHIS="-pi/2"; REGIONS=(--quick)
  SENS_M="60 70 80"; SENS_M_WIDE="175"; CASCADE_LEVELS=6
  CANTOR_PIECES=4096; CANTOR_COARSE=""; CANTOR_MC=200000
else
  N_TL=121; N_TR=161; F9_STEPS=2000; F10_W=1201; F14=81; T1=21
  SENS_BIF=1601; SENS_W=1001; HS_PHIS=$(seq -2.2 0.02 -0.6); CASCADE=()
  CERT_H=0.01; CERT_PHIS="-2 -pi/2 -1.37 -1"; REGIONS=()
  SENS_M="60 65 70 75 80"; SENS_M_WIDE="100 125 150 175 200"; CASCADE_LEVELS=12
  CANTOR_PIECES=262144; CANTOR_COARSE="4096 16384 65536"; CANTOR_MC=2000000
fi
echo "sens_m = $SENS_M" >> "$OUT/run_info.txt"
echo "sens_m_wide = $SENS_M_WIDE" >> "$OUT/run_info.txt"

# ------------------------------------------------------------------ experiments (paper parameters)
run exp fig05_biped "$BIN/fig05_biped" --out "$OUT"
run exp fig06_biped_landscapes "$BIN/fig06_biped_landscapes" --out "$OUT" --n-tau-l $N_TL --n-tau-r $N_TR -q
run exp fig07_ip "$BIN/fig07_ip" --out "$OUT"
run exp fig08_ip_landscapes "$BIN/fig08_ip_landscapes" --out "$OUT" --n-tau-l $N_TL --n-tau-r $N_TR -q
run exp fig09_bifurcation "$BIN/fig09_bifurcation" --out-dir "$OUT" --steps $F9_STEPS --checkpoint none -q
# w from -0.7 to -0.1 rad/s (step 0.0005 in full mode, the sensitivity grid's step): the freezing
# boundary of every Figs. 10-12 panel, including |theta_reset| = 0.05 (about 0.17 rad/s), lies on it
run exp fig10_12_maps "$BIN/fig10_12_maps" --out-dir "$OUT" --w-steps $F10_W --w-from -0.7 --w-to -0.1
run exp fig13_curves "$BIN/fig13_curves" --out-dir "$OUT"
run exp fig14_period3 "$BIN/fig14_period3" --out-dir "$OUT" --tl-steps $F14 --tr-steps $F14 --checkpoint none -q
run exp table1_effects "$BIN/table1_effects" --out-dir "$OUT" --samples $T1

# ------------------------------------------------------------------ proofs (optional binaries)
C="$OUT/certificates"
mkdir -p "$C/horseshoe_phi" "$C/steps"
proof prove-default prove-default --out "$C"
proof prove-periodic-orbit-p1-walking prove-periodic-orbit --period 1 --tau-l 2 --phi -1.57 --w0 -1.0 --certificate "$C/periodic-orbit-p1-fig10-walking.json"
proof prove-periodic-orbit-p1-window0 prove-periodic-orbit --period 1 --phi -0.76 --certificate "$C/periodic-orbit-p1-phi-0.76.json"
proof prove-periodic-orbit-p2-window1 prove-periodic-orbit --period 2 --phi -1.035 --certificate "$C/periodic-orbit-p2-phi-1.035.json"
if [ -f "$ROOT/proofs/data/cascade_guess.json" ]; then
  proof prove-cascade prove-cascade --guess "$ROOT/proofs/data/cascade_guess.json" "${CASCADE[@]}" --out "$C/cascade.json" --quiet
  # every level of the guess file (levels only: no windows, no horseshoes), so that the phi_inf
  # estimate of the report uses all levels that can be proven, not only the first six
  proof prove-cascade-levels prove-cascade --guess "$ROOT/proofs/data/cascade_guess.json" --levels $CASCADE_LEVELS --no-windows --no-chaos \
    --out "$C/cascade_levels.json" --quiet
else
  echo "[make_all] proof    prove-cascade                      not available (proofs/data/cascade_guess.json missing)"
  echo "prove-cascade,proof,not_available,,0" >> "$STATUS"
fi
# the map f at every proven period-doubling point (midpoint of the phi_k enclosure) on a fine w
# grid of the low-speed window: the report locates the two turning points of f there and where
# the maximum value f(c_max) lands relative to the minimum point c_min (the delta_k mechanism)
if [ -f "$C/cascade_levels.json" ]; then
  mkdir -p "$OUT/cascade_maps"
  while read -r k phi; do
    run exp "cascade_map_k$k" "$BIN/fog" maps --phi "$phi" --max-n 1 --w-from -0.6 --w-to -0.3 --w-steps 30001 \
      -o "$OUT/cascade_maps/level_$k.csv"
  done < <("$PY" -c 'import json,sys
for L in json.load(open(sys.argv[1]))["levels"]:
    if L.get("proven"):
        a, b = (float.fromhex(x) for x in L["phi"])
        print(L["k"], repr((a + b) / 2))' "$C/cascade_levels.json")
fi
# certified parameter regions: every box of the (tau_l, tau_r) plane of Fig. 14 and of the phi axis
# of Fig. 9 classified by what is proven for every parameter in it (prove-regions; CSV, not JSON)
proof prove-regions-tau prove-regions --plane tau "${REGIONS[@]}" --out "$OUT/regions_tau.csv" --checkpoint none --quiet
# full mode: the phi axis with the window classes (every speed of W freezes / freezes or leaves W),
# which decide most of the freezing stretch of the axis (about 1.9% undecided instead of 29%, about
# 1.5 min more on 2 cores); quick mode's 16 coarse cells are too wide for window proofs
PHI_WIN=(); [ $QUICK -eq 1 ] || PHI_WIN=(--window-classes)
proof prove-regions-phi prove-regions --plane phi "${REGIONS[@]}" "${PHI_WIN[@]}" --out "$OUT/regions_phi.csv" --checkpoint none --quiet
# the paper's closing hypothesis: at tau_l = 5.45 (candidate 11 of the committed cantor_search run,
# proofs/data/cantor_candidates.json) the never-freezing low speeds form a Cantor set of measure zero,
# every other speed of the window freezes; dim_H and the escape rate kappa enclosed. Coarser
# tilings (Cantor part only) give the nested Markov covers of the figure; cantor_search's Monte Carlo
# survival curve (double, seeded) is the figure's check of kappa.
if [ -f "$ROOT/proofs/data/cantor_candidates.json" ]; then
  CAND="$ROOT/proofs/data/cantor_candidates.json"
  proof prove-cantor prove-cantor --candidates "$CAND" --index 11 --pieces $CANTOR_PIECES --certificate "$C/cantor.json" \
    --components-out "$OUT/cantor_components_$CANTOR_PIECES.csv"
  for n in $CANTOR_COARSE; do
    proof "prove-cantor-$n" prove-cantor --candidates "$CAND" --index 11 --pieces "$n" --no-exits --components-out "$OUT/cantor_components_$n.csv"
  done
  if [ -x "$BIN/cantor_search" ]; then
    run exp cantor_survival "$BIN/cantor_search" --tau-l-from 5.45 --tau-l-to 5.45 --tau-l-steps 1 --samples $CANTOR_MC --max-steps 80 \
      -o "$OUT/cantor_scan_5.45.csv" --survival-out "$OUT/cantor_survival_5.45.csv"
  fi
else
  echo "[make_all] proof    prove-cantor                       not available (proofs/data/cantor_candidates.json missing)"
  echo "prove-cantor,proof,not_available,,0" >> "$STATUS"
fi
# entropy over phi: prove-horseshoe at each phi of a grid (a failed search is "no bound", not an error)
if [ -x "$BIN/prove-horseshoe" ]; then
  printf '[make_all] %-8s %-34s ' proof "prove-horseshoe over phi"
  n_ok=0; n_all=0
  for p in $HS_PHIS; do
    n_all=$((n_all + 1))
    if "$BIN/prove-horseshoe" --phi "$p" --certificate "$C/horseshoe_phi/phi_$p.json" > "$OUT/logs/horseshoe_phi_$p.log" 2>&1; then
      n_ok=$((n_ok + 1))
    fi
    if [ ! -f "$C/horseshoe_phi/phi_$p.json" ]; then  # no certificate written: record the attempt
      printf '{"kind": "covering", "verdict": "not_proven", "inputs": {"params": {"phi": "%s"}}}\n' "$p" > "$C/horseshoe_phi/phi_$p.json"
    fi
  done
  echo "$n_ok of $n_all phases proven"
  echo "prove-horseshoe-scan,proof,proven_${n_ok}_of_${n_all},0,0" >> "$STATUS"
else
  echo "[make_all] proof    prove-horseshoe over phi           not available"
  echo "prove-horseshoe-scan,proof,not_available,,0" >> "$STATUS"
  [ $STRICT -eq 1 ] && { echo "make_all.sh: --strict: prove-horseshoe missing" >&2; exit 1; }
fi
# certified regions: prove-step on a partition of w (step / freeze / not proven), refined once
if [ -x "$BIN/prove-step" ]; then
  printf '[make_all] %-8s %-34s ' proof "prove-step partition of w"
  CERT_H=$CERT_H CERT_PHIS="$CERT_PHIS" BIN="$BIN" C="$C" "$PY" - > "$OUT/logs/prove-step-partition.log" 2>&1 <<'PYEOF' || { echo "FAILED"; tail -5 "$OUT/logs/prove-step-partition.log"; exit 1; }
import json, os, subprocess
h = float(os.environ["CERT_H"]); phis = os.environ["CERT_PHIS"].split(); B = os.environ["BIN"]; C = os.environ["C"]
lo, hi = -0.6, -0.25
# rows: each phase at m = 70 kg, plus phi = -pi/2 for every m in [60, 80] kg (a mass box)
rows = [(ph, []) for ph in phis] + [("-pi/2", ["--m", "60", "--m-hi", "80"])]
def prove(i, ph, a, b, extra):
    path = os.path.join(C, "steps", "row%d_w%.6f_%.6f.json" % (i, a, b))
    subprocess.run([B + "/prove-step", "--phi", ph, "--w", repr(a), "--w-hi", repr(b), "--certificate", path] + extra,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not os.path.exists(path):
        pr = {"phi": ph}
        if extra:
            pr.update({"m": extra[1], "m_hi": extra[3]})
        json.dump({"kind": "step", "verdict": "not_verified", "inputs": {"params": pr, "w": repr(a), "w_hi": repr(b)}}, open(path, "w"))
    return json.load(open(path)).get("verdict"), path
for i, (ph, extra) in enumerate(rows):
    n = int(round((hi - lo) / h))
    for k in range(n):
        a = round(lo + k * h, 10); b = round(lo + (k + 1) * h, 10)
        v, path = prove(i, ph, a, b, extra)
        if v not in ("verified", "freezes"):      # refine the undecided box once into 10 pieces
            os.remove(path)
            for s in range(10):
                v2, _ = prove(i, ph, round(a + s * h / 10, 10), round(a + (s + 1) * h / 10, 10), extra)
        print(ph, a, b, v)
PYEOF
  echo "$(ls "$C/steps" | wc -l) boxes"
  echo "prove-step-partition,proof,done,0,0" >> "$STATUS"
else
  echo "[make_all] proof    prove-step partition of w          not available"
  echo "prove-step-partition,proof,not_available,,0" >> "$STATUS"
fi
# re-verification of every certificate by check-certificate in MPFI at 128 bits (periodic orbits,
# coverings, steps and the cascade certificates: levels, normal forms, windows, deltas, horseshoes);
# a re-run of the same code base in another precision, not an independent implementation
echo "certificate,kind,checker,exit_code" > "$C/checks.csv"
for f in "$C"/*.json "$C"/horseshoe_phi/*.json "$C"/steps/*.json; do
  [ -f "$f" ] || continue
  rel=${f#"$OUT/"}
  kind=$("$PY" -c 'import json,sys; j=json.load(open(sys.argv[1])); v=j.get("verdict", "proven" if j.get("all_proven") else "?"); print("step" if j.get("kind") == "step" and v in ("verified", "freezes") else (j.get("kind","?") if v == "proven" else "none"))' "$f")
  case $kind in
    periodic_orbit|covering|step|cascade) chk=check-certificate; args=("$f") ;;
    *) continue ;;
  esac
  if [ -x "$BIN/$chk" ]; then
    set +e; "$BIN/$chk" "${args[@]}" > "$OUT/logs/check_$(basename "$f" .json).log" 2>&1; rc=$?; set -e
  else
    rc=not_available
  fi
  echo "$rel,$kind,$chk,$rc" >> "$C/checks.csv"
done
printf '[make_all] %-8s %-34s %s\n' check "re-verify certificates" "$(tail -n +2 "$C/checks.csv" | awk -F, '$4=="0"{a++} {n++} END{printf "%d of %d accepted", a, n}')"
# ------------------------------------------------------------------ sensitivity (m and readings)
# Variants: m in SENS_M (and, for the map quantities only, SENS_M_WIDE) with the default readings
# of docs/MODEL.md; "eq38": m = 70 with the reset factor cos(theta_n)
# = cos 0.1 of Eq. (38): --hip-rule fixed --theta-h 0.1 and tau_r scaled by sin(0.2)/sin(0.1) so
# that the push-off B = tau_r sin(theta_h)/(m l) is unchanged (B is the only other use of theta_h).
TR_EQ38=$("$PY" -c 'import math; print(repr(35 * math.sin(0.2) / math.sin(0.1)))')
sens_variant() {  # name m extra-args...
  local v=$1 m=$2
  shift 2
  local D="$OUT/sens/$v"
  mkdir -p "$D"
  echo "m = $m" > "$D/variant.txt"
  echo "args = $*" >> "$D/variant.txt"
  run sens "sens_${v}_bifurcation" "$BIN/fog" bifurcation --m "$m" "$@" --param phi --from -2.2 --to -0.6 --steps $SENS_BIF \
    --checkpoint none -q -o "$D/bifurcation.csv"
  run sens "sens_${v}_freeze" "$BIN/fog" maps --m "$m" "$@" --max-n 1 --w-from -0.7 --w-to -0.2 --w-steps $SENS_W -o "$D/freeze_maps.csv"
  run sens "sens_${v}_fold" "$BIN/fog" fixed-points --m "$m" "$@" --param tau_l --q-min 0 --q-max 10 --x-min -0.7 --x-max -0.25 \
    --phi -1.57 -o "$D/fold_curves.csv" --events "$D/fold_events.csv"
}
for m in $SENS_M $SENS_M_WIDE; do
  sens_variant "m$m" "$m"
done
sens_variant eq38_m70 70 --hip-rule fixed --theta-h 0.1 --tau-r "$TR_EQ38"
# l = 0.7 m: the leg length of the paper's Sec. 2.2 estimate l omega1^2 = 0.7 x 0.8^2 (the model
# sections use l = 0.6 m)
sens_variant l07_m70 70 --l 0.7
for m in $SENS_M; do
  mkdir -p "$OUT/sens/fig07_m$m"
  run sens "sens_fig07_m$m" "$BIN/fig07_ip" --m "$m" --out "$OUT/sens/fig07_m$m"
done

# ------------------------------------------------------------------ clinical questions (exploration, double precision)
# stride-time CV over phi and the (tau_l, tau_r) plane, with the proven phi_k when the cascade
# certificate exists; predictability of a freeze at a transient-chaos point; shrinking steps
if [ $QUICK -eq 1 ]; then CL_PHI=400; CL_ZOOM=300; CL_TAU=21; CL_PW=100; CL_SHW=10; CL_SHB=4; else CL_PHI=2000; CL_ZOOM=1500; CL_TAU=81; CL_PW=400; CL_SHW=40; CL_SHB=12; fi
CL_MARKS=()
[ -f "$C/cascade_levels.json" ] && CL_MARKS=(--cascade "$C/cascade_levels.json")
run exp variability_phi "$BIN/fog" variability --q-from -2pi --q-to 0 --q-steps $CL_PHI "${CL_MARKS[@]}" -o "$OUT/variability_phi.csv" --checkpoint none -q
run exp variability_cascade "$BIN/fog" variability --q-from -1.42 --q-to -1.2 --q-steps $CL_ZOOM "${CL_MARKS[@]}" -o "$OUT/variability_cascade.csv" --checkpoint none -q
run exp variability_tau "$BIN/fog" variability --param tau_l --q-from 0 --q-to 10 --q-steps $CL_TAU --param2 tau_r --q2-from 20 --q2-to 60 --q2-steps $CL_TAU \
  "${CL_MARKS[@]}" -o "$OUT/variability_tau.csv" --checkpoint none -q
run exp predictability "$BIN/fog" predictability --tau-l 4.25 --tau-r 27 --w-count $CL_PW -o "$OUT/predictability.csv" \
  --summary "$OUT/predictability_summary.csv" --checkpoint none -q
run exp shrinking_ip "$BIN/fog" shrinking --w0-steps $CL_SHW -o "$OUT/shrinking_ip.csv" --summary "$OUT/shrinking_ip_summary.csv" --checkpoint none -q
run exp shrinking_biped "$BIN/fog" shrinking --model biped --w0-steps $CL_SHB -o "$OUT/shrinking_biped.csv" \
  --summary "$OUT/shrinking_biped_summary.csv" --checkpoint none -q
# ------------------------------------------------------------------ noise: freezing statistics
# Monte Carlo of noisy walkers (fog noise): phase jitter sigma_phi swept, seeded (deterministic).
if [ $QUICK -eq 1 ]; then NOISE=(--walkers 200 --steps 200 --sweep sigma-phi 0:0.1:6); else
  NOISE=(--walkers 4000 --steps 500 --sweep sigma-phi 0:0.12:13); fi
run exp noise_sigma_phi "$BIN/fog" noise "${NOISE[@]}" --seed 1 --checkpoint none -q -o "$OUT/noise_walkers.csv" \
  --survival "$OUT/noise_survival.csv" --summary "$OUT/noise_summary.csv"
# ------------------------------------------------------------------ interventions (cadence, step length, sway, push-off)
# fog interventions: the proven safe band, basin boundary and no-slow-walking per value; the basin
# theorem at the defaults and the smallest changes that provably remove every low-speed orbit
# (prove-interventions: push-off past the fold near tau_r = 46.03 over a box, with the slow-walking
# witness at 46; step length over a theta_reset box from -0.0545 up (450 boxes of 1e-5 to -0.05 in
# full mode, about 30 s on 2 cores; 2 boxes in quick mode) with the witness at -0.0552).
if [ $QUICK -eq 1 ]; then IV_N=6; IV_SW=21; IV_CENSUS=50; IV_PO=(--box-hi 46.105 --pieces 1); IV_SL=(--box-hi -0.05448 --pieces 2); else
  IV_N=21; IV_SW=101; IV_CENSUS=200; IV_PO=(--box-hi 46.2 --pieces 20); IV_SL=(--box-hi -0.05 --pieces 450); fi
for iv in cadence step-length push-off; do
  run exp "interventions_$iv" "$BIN/fog" interventions --intervention "$iv" --steps $IV_N --census $IV_CENSUS --checkpoint none -q \
    -o "$OUT/interventions_$iv.csv"
done
run exp interventions_sway "$BIN/fog" interventions --intervention sway --steps $IV_SW --checkpoint none -q -o "$OUT/interventions_sway.csv"
proof prove_basin_boundary prove-interventions --certificate "$C/basin_boundary.json"
proof prove_no_slow_walking_push_off prove-interventions --intervention push-off --box-lo 46.1 "${IV_PO[@]}" --witness 46 \
  --certificate "$C/no_slow_walking_push_off.json"
proof prove_no_slow_walking_step_length prove-interventions --intervention step-length --box-lo -0.0545 "${IV_SL[@]}" \
  --witness -0.0552 --certificate "$C/no_slow_walking_step_length.json"

# ------------------------------------------------------------------ linear against nonlinear
# The small-angle stance equation (Eq. 11, closed form, `--model ip`) against Eq. (10) with
# sin(theta) (`--model ip-nonlinear`, Taylor integration; validated Taylor integration in the
# proofs): the same programs with the same flags, once per model. Read by the report's section
# "Linear against nonlinear" and plot_linear_nonlinear.py.
# (quick: about 30 s for both models on the shared 2-core machine; full: about 4 min)
if [ $QUICK -eq 1 ]; then NL9=200; NL14=9; NL_LEVELS=2; else NL9=$F9_STEPS; NL14=31; NL_LEVELS=5; fi
NL="$OUT/nonlinear"
rm -rf "$NL"
mkdir -p "$NL"
for model in ip ip-nonlinear; do
  run exp "nl_bifurcation_$model" "$BIN/fog" bifurcation --model $model --steps $NL9 --checkpoint none -q \
    -o "$NL/bifurcation_$model.csv"
  run exp "nl_period3_$model" "$BIN/fog" period3-region --model $model --tl-steps $NL14 --tr-steps $NL14 --w-steps 500 \
    --checkpoint none -q -o "$NL/period3_$model.csv"
  run exp "nl_maps_$model" "$BIN/fog" maps --model $model --max-n 1 --w-from -0.7 --w-to -0.1 --w-steps $F10_W \
    -o "$NL/maps_$model.csv" --crossings "$NL/crossings_$model.csv"
  # the Fig. 10 fold: continuation of f(x) = x in tau_l at phi = -1.57 (fog fixed-points, as Fig. 13A)
  run exp "nl_fold_$model" "$BIN/fog" fixed-points --model $model -n 1 --q-min 3 --q-max 5 --x-min -0.6 --x-max -0.3 \
    --seed-q 5 --seed-x 100 -o "$NL/fold_curves_$model.csv" --events "$NL/fold_events_$model.csv"
  proof "nl_period3_proof_$model" prove-periodic-orbit --period 3 --model $model --certificate "$NL/periodic-orbit-p3-$model.json"
  proof "nl_freezing_boundary_$model" prove-step --model $model --freezing-boundary --w -0.42 --w-hi -0.36 \
    --boundary-tol 1e-10 --certificate "$NL/freezing-boundary-$model.json"
done
if [ -f "$ROOT/proofs/data/cascade_guess.json" ]; then
  for model in ip ip-nonlinear; do
    proof "nl_cascade_$model" prove-cascade --model $model --guess "$ROOT/proofs/data/cascade_guess.json" --levels $NL_LEVELS \
      --no-windows --no-chaos --out "$NL/cascade-$model.json" --quiet
  done
fi

# the INDEPENDENT checker fog-check (FLINT/Arb, its own model and algorithms, checker/) on every
# certificate and region CSV, the interventions' and the nonlinear model's included (so it runs after
# them); exit 0 = every claim re-proven (checker/README.md)
echo "certificate,checker,exit_code" > "$C/fog_check.csv"
for f in "$C"/*.json "$C"/horseshoe_phi/*.json "$C"/steps/*.json "$OUT"/regions_tau.csv "$OUT"/regions_phi.csv "$OUT"/nonlinear/*.json; do
  [ -f "$f" ] || continue
  rel=${f#"$OUT/"}
  if [ -x "$BIN/fog-check" ]; then
    set +e; "$BIN/fog-check" "$f" > "$OUT/logs/fog_check_$(basename "$f" | tr '/' '_').log" 2>&1; rc=$?; set -e
  else
    rc=not_available
  fi
  echo "$rel,fog-check,$rc" >> "$C/fog_check.csv"
done
printf '[make_all] %-8s %-34s %s\n' check "fog-check (independent, Arb)" "$(tail -n +2 "$C/fog_check.csv" | awk -F, '$3=="0"{a++} {n++} END{printf "%d of %d confirmed", a, n}')"

# ------------------------------------------------------------------ figures (PNG + PDF)
FG="$OUT/figures"
BATCH="$OUT/logs/plots.tsv"
: > "$BATCH"
plot() {  # plot <name> <script> <args...>: queued, run by plot_extra.py batch (PNG at dpi 110 + PDF)
  local name=$1 script=$2
  shift 2
  local IFS=$'\t'
  echo "$name	$HERE/$script	$*" >> "$BATCH"
}
plot plot_fig05 plot_fig05.py --dir "$OUT" --png "$FG/fig05_biped.png"
plot plot_fig06 plot_fig06.py --dir "$OUT" --png "$FG/fig06_biped_landscapes.png"
plot plot_fig07 plot_fig07.py --dir "$OUT" --png "$FG/fig07_ip.png"
plot plot_fig08 plot_fig08.py --dir "$OUT" --png "$FG/fig08_ip_landscapes.png"
plot plot_fig09 plot_fig09.py "$OUT/fig09_bifurcation.csv" "$FG/fig09_bifurcation.png"
for f in fig10 fig11 fig12a fig12b; do
  plot "plot_$f" plot_maps.py "$OUT/${f}_maps.csv" "$OUT/${f}_crossings.csv" "$FG/${f}_maps.png"
done
for f in fig13a fig13b fig13c fig13d fig13p3; do
  plot "plot_$f" plot_fig13.py "$OUT/${f}_curves.csv" "$OUT/${f}_events.csv" "$FG/${f}_curves.png"
done
plot plot_noise plot_noise.py "$OUT/noise_survival.csv" "$OUT/noise_summary.csv" "$FG/noise_freezing.png"
plot plot_fig14 plot_fig14.py "$OUT/fig14_period3.csv" "$FG/fig14_period3.png"
plot plot_linear_nonlinear plot_linear_nonlinear.py --dir "$NL" --out "$FG"
plot plot_variability plot_variability.py --phi "$OUT/variability_phi.csv" --zoom "$OUT/variability_cascade.csv" --tau "$OUT/variability_tau.csv" --png "$FG/variability.png"
plot plot_predictability plot_predictability.py "$OUT/predictability_summary.csv" "$FG/predictability.png"
plot plot_interventions plot_interventions.py "$OUT/interventions_cadence.csv" "$OUT/interventions_step-length.csv" \
  "$OUT/interventions_push-off.csv" "$OUT/interventions_sway.csv" "$FG/interventions.png"
plot plot_shrinking plot_shrinking.py "$OUT/shrinking_ip.csv" "$OUT/shrinking_biped.csv" "$FG/shrinking.png"
for what in lyapunov entropy certified sensitivity; do
  plot "plot_$what" plot_extra.py "$what" --dir "$OUT"
done
if [ -f "$C/cantor.json" ] && [ -f "$OUT/cantor_survival_5.45.csv" ]; then
  KAPPA=$("$PY" -c 'import json,sys; k=json.load(open(sys.argv[1]))["claims"]["kappa"]; print(repr(float.fromhex(k[0])), repr(float.fromhex(k[1])))' "$C/cantor.json")
  CARGS=()
  for n in $CANTOR_COARSE $CANTOR_PIECES; do
    [ -f "$OUT/cantor_components_$n.csv" ] && CARGS+=(--components "$OUT/cantor_components_$n.csv")
  done
  # shellcheck disable=SC2086
  plot plot_cantor plot_cantor.py "${CARGS[@]}" --survival "$OUT/cantor_survival_5.45.csv" --kappa $KAPPA --out "$FG"
fi
if [ -f "$OUT/regions_tau.csv" ] && [ -f "$OUT/regions_phi.csv" ]; then
  plot plot_regions plot_regions.py --csv "$OUT/regions_tau.csv" --csv "$OUT/regions_phi.csv" --out "$FG"
fi
set +e
"$PY" "$HERE/plot_extra.py" batch --dpi 110 "$BATCH" 2> "$OUT/logs/plots.log"
rc=$?
set -e
if [ $rc -ne 0 ]; then
  echo "make_all.sh: plotting failed; end of $OUT/logs/plots.log:" >&2
  tail -n 20 "$OUT/logs/plots.log" >&2
  echo "plots,plot,failed,$rc,0" >> "$STATUS"
  exit 1
fi
echo "plots,plot,ok,0,0" >> "$STATUS"

T_END=$(date +%s)
echo "seconds = $((T_END - T_START))" >> "$OUT/run_info.txt"
echo "[make_all] experiments, proofs, figures done in $((T_END - T_START)) s"

# ------------------------------------------------------------------ report
REPORT_ARGS=(--dir "$OUT")
[ $PUBLISH -eq 1 ] && REPORT_ARGS+=(--publish "$HERE/report")
run report make_report "$PY" "$HERE/make_report.py" "${REPORT_ARGS[@]}"
echo "[make_all] report: $OUT/REPORT.md (numbers: $OUT/report_numbers.json)"
