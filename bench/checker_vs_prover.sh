#!/usr/bin/env bash
# The independent checker's time against the prover's, per certificate kind, measured in one run:
# each prover writes its certificate, then prover and fog-check run in turn (A B A B ...), each as a
# whole process under /usr/bin/time; the table gives the median CPU seconds (user + sys) of each
# and the median of the pairwise ratios fog-check / prover (pairs cancel the machine's drift).
#
#   bash bench/checker_vs_prover.sh [--bin DIR] [--runs N] [--full] [--out FILE.md]
#
# Default: every kind at the sizes the tests use (about 3 min on 2 cores). --full adds the
# make_all full-mode certificates that take minutes (12-level cascade, 262144-piece Cantor proof,
# the default tau plane, the 20-box push-off certificate and the phi axis with the window classes;
# about 27 min more).
# fog-check runs with its default threads (2); the provers with theirs.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BIN="$ROOT/build/bin"
RUNS=5
FULL=0
OUTMD=""
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) BIN="$2"; shift 2 ;;
    --runs) RUNS="$2"; shift 2 ;;
    --full) FULL=1; shift ;;
    --out) OUTMD="$2"; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) echo "checker_vs_prover.sh: unknown argument '$1' (allowed: --bin DIR, --runs N >= 1, --full, --out FILE)" >&2; exit 2 ;;
  esac
done
case "$RUNS" in ''|*[!0-9]*) echo "checker_vs_prover.sh: --runs must be an integer >= 1 (got '$RUNS')" >&2; exit 2 ;; esac
[ "$RUNS" -ge 1 ] || { echo "checker_vs_prover.sh: --runs must be >= 1 (got $RUNS)" >&2; exit 2; }
for b in fog-check prove-step prove-periodic-orbit prove-horseshoe prove-cascade prove-cantor prove-regions prove-interventions; do
  [ -x "$BIN/$b" ] || { echo "checker_vs_prover.sh: $BIN/$b not found (build first, or give --bin)" >&2; exit 2; }
done
W="$(mktemp -d)"
trap 'rm -rf "$W"' EXIT
CAND="$ROOT/proofs/data/cantor_candidates.json"
GUESS="$ROOT/proofs/data/cascade_guess.json"

# name | certificate file | prover command (writes the certificate)
KINDS=(
  "step, w = -0.42|$W/step.json|$BIN/prove-step --w -0.42 --certificate $W/step.json"
  "periodic orbit p = 3 (defaults)|$W/p3.json|$BIN/prove-periodic-orbit --period 3 --certificate $W/p3.json"
  "periodic orbit p = 2, phi = -1.035|$W/p2.json|$BIN/prove-periodic-orbit --period 2 --phi -1.035 --certificate $W/p2.json"
  "covering relations / entropy (prove-horseshoe)|$W/hs.json|$BIN/prove-horseshoe --certificate $W/hs.json"
  "cascade, 3 levels + windows + deltas|$W/cascade3.json|$BIN/prove-cascade --guess $GUESS --levels 3 --no-chaos --out $W/cascade3.json --quiet"
  "cascade, 6 levels + windows + deltas + horseshoes|$W/cascade6.json|$BIN/prove-cascade --guess $GUESS --out $W/cascade6.json --quiet"
  "Cantor set, tau_l = 5.45, 4096 pieces|$W/cantor.json|$BIN/prove-cantor --candidates $CAND --index 11 --pieces 4096 --certificate $W/cantor.json"
  "regions, tau plane --quick|$W/rtau_q.csv|$BIN/prove-regions --plane tau --quick --out $W/rtau_q.csv --checkpoint none --quiet"
  "regions, phi axis --quick|$W/rphi_q.csv|$BIN/prove-regions --plane phi --quick --out $W/rphi_q.csv --checkpoint none --quiet"
  "basin boundary at the defaults|$W/basin.json|$BIN/prove-interventions --certificate $W/basin.json"
  "no slow walking: push-off tau_r in [46.1, 46.105]|$W/po.json|$BIN/prove-interventions --intervention push-off --box-lo 46.1 --box-hi 46.105 --pieces 1 --witness 46 --certificate $W/po.json"
  "no slow walking: step length -0.0545|$W/sl.json|$BIN/prove-interventions --intervention step-length --box-lo -0.0545 --box-hi -0.0545 --witness -0.0552 --certificate $W/sl.json"
  "no slow walking: step length theta_reset in [-0.0545, -0.05448], 2 boxes|$W/slb.json|$BIN/prove-interventions --intervention step-length --box-lo -0.0545 --box-hi -0.05448 --pieces 2 --witness -0.0552 --certificate $W/slb.json"
  "nonlinear: periodic orbit p = 3|$W/nlp3.json|$BIN/prove-periodic-orbit --period 3 --model ip-nonlinear --certificate $W/nlp3.json"
  "nonlinear: freezing boundary|$W/nlfb.json|$BIN/prove-step --model ip-nonlinear --freezing-boundary --w -0.42 --w-hi -0.36 --boundary-tol 1e-10 --certificate $W/nlfb.json"
  "nonlinear: cascade, 2 levels|$W/nlc.json|$BIN/prove-cascade --model ip-nonlinear --guess $GUESS --levels 2 --no-windows --no-chaos --out $W/nlc.json --quiet"
)
if [ $FULL -eq 1 ]; then
  KINDS+=(
    "cascade, 12 levels (levels only)|$W/cascade12.json|$BIN/prove-cascade --guess $GUESS --levels 12 --no-windows --no-chaos --out $W/cascade12.json --quiet"
    "Cantor set, 262144 pieces|$W/cantor_full.json|$BIN/prove-cantor --candidates $CAND --index 11 --pieces 262144 --certificate $W/cantor_full.json"
    "regions, default tau plane|$W/rtau.csv|$BIN/prove-regions --plane tau --out $W/rtau.csv --checkpoint none --quiet"
    "no slow walking: push-off tau_r in [46.1, 46.2], 20 boxes (make_all full mode)|$W/po20.json|$BIN/prove-interventions --intervention push-off --box-lo 46.1 --box-hi 46.2 --pieces 20 --witness 46 --certificate $W/po20.json"
    "regions, phi axis --window-classes|$W/rphi.csv|$BIN/prove-regions --plane phi --window-classes --out $W/rphi.csv --checkpoint none --quiet"
  )
fi

run_reps() {  # the command REPS times; its first non-zero exit code (or 0) in $W/rc
  local i
  for ((i = 0; i < REPS; ++i)); do
    "$@" > "$W/stdout.txt" 2> "$W/stderr.txt" || { echo $? > "$W/rc"; return 0; }
  done
  echo 0 > "$W/rc"
}
cpu_of() {  # CPU seconds (user + sys, ms resolution) per run of the command, over REPS runs
  local TIMEFORMAT="%3U %3S"
  { time run_reps "$@"; } 2> "$W/time.txt"
  awk -v r="$REPS" '{printf "%.5f\n", ($1 + $2) / r}' "$W/time.txt"
}
median() { sort -g | awk '{a[NR] = $1} END {if (NR % 2) print a[(NR + 1) / 2]; else printf "%.4f\n", (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

{
  echo "| certificate | prover CPU s (median) | fog-check CPU s (median) | ratio (median of pairs) | fog-check |"
  echo "|---|---|---|---|---|"
} > "$W/table.md"
worst=0
for k in "${KINDS[@]}"; do
  IFS='|' read -r name cert cmd <<< "$k"
  runs=$RUNS
  case "$name" in "cascade, 12"*|"Cantor set, 262144"*|"regions, default"*|"regions, phi axis --w"*) runs=1 ;; esac
  : > "$W/p.txt"; : > "$W/c.txt"; : > "$W/r.txt"
  verdict="confirmed"
  # short runs are repeated inside one timing (at least about 0.5 s of prover CPU per timing)
  REPS=1
  if [ "$runs" -gt 1 ]; then
    # shellcheck disable=SC2086
    first=$(cpu_of $cmd)
    REPS=$(awk -v t="$first" 'BEGIN {r = (t > 0 ? int(0.5 / t) + 1 : 50); if (r > 50) r = 50; print r}')
  fi
  for ((i = 0; i < runs; ++i)); do
    # shellcheck disable=SC2086
    p=$(cpu_of $cmd)
    if [ "$(cat "$W/rc")" != 0 ]; then verdict="prover exit $(cat "$W/rc")"; fi
    c=$(cpu_of "$BIN/fog-check" "$cert")
    if [ "$(cat "$W/rc")" != 0 ]; then verdict="NOT CONFIRMED (exit $(cat "$W/rc"))"; fi
    echo "$p" >> "$W/p.txt"; echo "$c" >> "$W/c.txt"
    awk -v a="$c" -v b="$p" 'BEGIN {printf "%.4f\n", (b > 0 ? a / b : 0)}' >> "$W/r.txt"
  done
  pm=$(median < "$W/p.txt"); cm=$(median < "$W/c.txt"); rm_=$(median < "$W/r.txt")
  echo "| $name | $pm | $cm | $rm_ | $verdict |" >> "$W/table.md"
  echo "[checker_vs_prover] $name: prover $pm s, fog-check $cm s, ratio $rm_ ($verdict; $runs runs of $REPS)" >&2
  worst=$(awk -v a="$worst" -v b="$rm_" 'BEGIN {print (b > a ? b : a)}')
done
echo "" >> "$W/table.md"
echo "Largest median ratio: $worst ($(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ), $RUNS runs per kind)" >> "$W/table.md"
cat "$W/table.md"
if [ -n "$OUTMD" ]; then cp "$W/table.md" "$OUTMD.tmp" && mv "$OUTMD.tmp" "$OUTMD"; fi
