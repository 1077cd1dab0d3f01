#!/usr/bin/env bash
# prove-regions (proofs/prove-regions.cpp): a tiny certified tiling, then
#  1. kill -9 once the first checkpoint exists, resume (other thread count): byte-identical CSV
#     to an uninterrupted run, the resumed run reports loaded cells, the checkpoint is removed;
#  2. shards 0/3, 1/3, 2/3 merged (reverse order) with --merge: byte-identical to the full run;
#     a missing shard is refused;
#  3. a checkpoint of another run is refused (exit 1);
#  4. --undecided-depth refines only the undecided boxes;
#  5. an attracting fixed point inside W whose band reaches past W's lower end (phi near -4.2,
#     fixed point -0.762, band down to about -0.81) is classified attracting_p1 (the class follows
#     the orbit; its band is only required to trap), and fog-check confirms the row;
#  6. bad input exits 2 with a message naming the parameter.
# --no-timing writes 0 in the seconds column so that reruns are byte-identical.
# Usage: bash regions.sh <bin-dir>
set -u
BIN="${1:?usage: $0 <bin-dir>}"
PR="$BIN/prove-regions"
T="$(mktemp -d)"
PID=
trap '[ -n "$PID" ] && kill -9 $PID 2>/dev/null; rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

ARGS=(--coarse 5x5 --max-depth 1 --p3-depth 0 --no-timing -q)

"$PR" "${ARGS[@]}" --threads 2 --out "$T/ref.csv" > "$T/ref.out" || fail "reference run failed (exit $?)"
[ -s "$T/ref.csv" ] || fail "reference output empty"
grep -q '^cell,depth,tau_l_lo,tau_l_hi,tau_r_lo,tau_r_hi,class,' "$T/ref.csv" || fail "column line missing"
grep -q '^# tau_l = swept' "$T/ref.csv" || fail "parameter header missing"
grep -q 'boxes/s' "$T/ref.out" || fail "no throughput line: $(cat "$T/ref.out")"
grep -q '^fast_walking ' "$T/ref.out" || fail "no proven fast-walking box (attracting orbit with a band) in the tiny run: $(cat "$T/ref.out")"
grep -q '^w0_freezes  *[1-9]' "$T/ref.out" || fail "no box where the walk from w0 is proven to freeze: $(cat "$T/ref.out")"
grep -q '^undecided_fraction=0\.[0-9]*$' "$T/ref.out" || fail "no undecided_fraction=<x> line: $(cat "$T/ref.out")"
grep -q '^depth  *undecided' "$T/ref.out" || fail "no table of the undecided fraction against the depth: $(cat "$T/ref.out")"
[ "$(grep -A1 '^undecided_fraction=' "$T/ref.out" | tail -1 | awk '{print $1}')" = class ] || fail "the class table does not follow undecided_fraction"
grep -v '^#' "$T/ref.csv" | grep -q 'nan' && fail "NaN in the output"

# --- --undecided-depth 1 refines exactly the undecided boxes: more rows, every proven box of the
#     reference run is still there, and the undecided area does not grow ---
"$PR" "${ARGS[@]}" --undecided-depth 1 --out "$T/ud.csv" > /dev/null || fail "--undecided-depth 1 run failed"
grep -q '^# undecided_depth = 1' "$T/ud.csv" || fail "undecided_depth missing from the header"
awk -F, -v ref="$T/ref.csv" '
  function area(a, b, c, d) { return (b - a) * (d - c) }
  BEGIN { while ((getline l < ref) > 0) { if (l ~ /^#/ || l ~ /^cell/) continue; split(l, f, ",");
          if (f[7] == "undecided") u0 += area(f[3], f[4], f[5], f[6]); else proven[f[3] "," f[4] "," f[5] "," f[6]] = f[7]; n0++ } }
  /^#/ || /^cell/ { next }
  { n1++; if ($7 == "undecided") u1 += area($3, $4, $5, $6); k = $3 "," $4 "," $5 "," $6; if (k in proven) seen++ }
  END { np = length(proven);
        if (n1 <= n0) { print "no more rows (" n1 " vs " n0 ")"; exit 1 }
        if (seen != np) { print "proven boxes changed: " seen " of " np " kept"; exit 1 }
        if (u1 > u0 + 1e-9) { print "undecided area grew: " u1 " > " u0; exit 1 } }' "$T/ud.csv" ||
  fail "--undecided-depth 1 is not a refinement of the undecided boxes"

# --- a repeated orbit never gets a minimal period (the false-theorem regression) ---
#     --periods 6,9 makes the prover try the detected period-2 (phi = -1.035) and period-3
#     (defaults) orbits as 6- and 9-point candidates; the engine proves the orbit but must refuse the
#     minimal period. Control: the same boxes with the true period listed are proven attracting.
RP=(--coarse 2 --max-depth 0 --chaos-depth 0 --no-timing -q --checkpoint none)
"$PR" --plane phi --phi-lo -1.0351 --phi-hi -1.0349 "${RP[@]}" --periods 2 --out "$T/p2.csv" > /dev/null || fail "period-2 control run failed"
[ "$(grep -c ',attracting_p2,' "$T/p2.csv")" -eq 2 ] || fail "control: the period-2 boxes are not proven attracting_p2: $(cat "$T/p2.csv")"
"$PR" --plane phi --phi-lo -1.0351 --phi-hi -1.0349 "${RP[@]}" --periods 6,9 --out "$T/p6.csv" > /dev/null || fail "period-6 run failed"
grep -q 'attracting_p6' "$T/p6.csv" && fail "a period-2 orbit tripled was given minimal period 6: $(cat "$T/p6.csv")"
[ "$(grep -c 'cannot exclude period 2' "$T/p6.csv")" -eq 2 ] || fail "no 'cannot exclude period 2' reason: $(cat "$T/p6.csv")"
TP=(--plane tau --tau-l-lo 4.9999 --tau-l-hi 5.0001 --tau-r-lo 34.9999 --tau-r-hi 35.0001 --coarse 1x1 --max-depth 0
    --p3-depth 0 --no-period3 --no-chaos --no-timing -q --checkpoint none)
"$PR" "${TP[@]}" --periods 3 --out "$T/p3.csv" > /dev/null || fail "period-3 control run failed"
grep -q ',attracting_p3,' "$T/p3.csv" || fail "control: the period-3 box is not proven attracting_p3: $(cat "$T/p3.csv")"
for P in 6 9 6,9; do
  "$PR" "${TP[@]}" --periods $P --out "$T/p3x.csv" > /dev/null || fail "--periods $P run failed"
  grep -q 'attracting_p[69]' "$T/p3x.csv" && fail "a repeated period-3 orbit was given minimal period $P: $(cat "$T/p3x.csv")"
  grep -q 'cannot exclude period 3' "$T/p3x.csv" || fail "--periods $P: no 'cannot exclude period 3' reason: $(cat "$T/p3x.csv")"
done

# --- kill -9 midway, then resume ---
"$PR" "${ARGS[@]}" --threads 1 --checkpoint-every 0.05 --out "$T/run.csv" > /dev/null &
PID=$!
for i in $(seq 1 600); do
  [ -s "$T/run.csv.ckpt" ] && grep -q '^cell ' "$T/run.csv.ckpt" && break
  kill -0 $PID 2>/dev/null || break
  sleep 0.05
done
grep -q '^cell ' "$T/run.csv.ckpt" 2>/dev/null || fail "no checkpoint with a finished cell appeared before the run ended"
kill -9 $PID 2>/dev/null
wait $PID 2>/dev/null
PID=
[ -e "$T/run.csv" ] && fail "a killed run left an output file (must be atomic)"
# a tampered copy of the checkpoint (a class relabelled as attracting_p6, or one digit changed) is
# refused on resume with exit 2 and no output
for how in relabel digit; do
  if [ $how = relabel ]; then
    awk 'BEGIN{d=0} /^cell /{print; next} !d && match($0, /,(undecided|fast_walking|attracting_p[0-9]+|entropy|window_freezes|no_survivor),/) {
           sub(/,(undecided|fast_walking|attracting_p[0-9]+|entropy|window_freezes|no_survivor),/, ",attracting_p6,"); d=1 } {print}' \
      "$T/run.csv.ckpt" > "$T/tam.csv.ckpt"
  else
    awk 'BEGIN{d=0} /^cell /{print; next} !d && match($0, /[0-9]\.[0-9]/) { c = substr($0, RSTART, 1); n = (c == "9") ? "8" : c + 1;
           $0 = substr($0, 1, RSTART - 1) n substr($0, RSTART + 1); d=1 } {print}' "$T/run.csv.ckpt" > "$T/tam.csv.ckpt"
  fi
  cmp -s "$T/run.csv.ckpt" "$T/tam.csv.ckpt" && fail "tamper ($how) did not change the checkpoint"
  "$PR" --coarse 5x5 --max-depth 1 --p3-depth 0 --no-timing --threads 2 --out "$T/tam.csv" > /dev/null 2> "$T/tam.err"
  rc=$?
  [ $rc -eq 2 ] || fail "tampered checkpoint ($how) not refused with exit 2 (exit $rc): $(cat "$T/tam.err")"
  grep -q "corrupted" "$T/tam.err" || fail "tampered checkpoint ($how): message does not say corrupted: $(cat "$T/tam.err")"
  [ -e "$T/tam.csv" ] && fail "a run with a tampered checkpoint ($how) wrote output"
  rm -f "$T/tam.csv.ckpt"
done
"$PR" --coarse 5x5 --max-depth 1 --p3-depth 0 --no-timing --threads 2 --out "$T/run.csv" > /dev/null 2> "$T/resume.err" ||
  fail "resumed run failed: $(cat "$T/resume.err")"
grep -q "resumed [1-9][0-9]* of 25 coarse cells" "$T/resume.err" || fail "resumed run did not load the checkpoint: $(cat "$T/resume.err")"
cmp -s "$T/ref.csv" "$T/run.csv" || fail "resumed output differs from the uninterrupted run"
[ -e "$T/run.csv.ckpt" ] && fail "checkpoint not removed after completion"

# --- shards + merge ---
for i in 0 1 2; do
  "$PR" "${ARGS[@]}" --shard $i/3 --out "$T/s$i.csv" > /dev/null || fail "shard $i/3 failed"
  grep -q "^# shard = $i/3" "$T/s$i.csv" || fail "shard line missing in shard $i"
done
"$PR" --merge --out "$T/merged.csv" "$T/s2.csv" "$T/s1.csv" "$T/s0.csv" > /dev/null || fail "merge failed"
cmp -s "$T/ref.csv" "$T/merged.csv" || fail "merged shards differ from the unsharded run"
"$PR" --merge --out "$T/bad.csv" "$T/s0.csv" "$T/s2.csv" > /dev/null 2> "$T/merge.err"
[ $? -eq 2 ] || fail "merge with a missing shard did not exit 2"
grep -q "shard 1/3 missing" "$T/merge.err" || fail "missing-shard message: $(cat "$T/merge.err")"

# --- a checkpoint of another run is refused (exit 1, no output) ---
printf 'prove-regions checkpoint 2\nfingerprint 1234\n' > "$T/other.csv.ckpt"
"$PR" "${ARGS[@]}" --out "$T/other.csv" > /dev/null 2> "$T/other.err"
[ $? -eq 1 ] || fail "foreign checkpoint did not exit 1"
grep -q "belongs to another run" "$T/other.err" || fail "foreign checkpoint message: $(cat "$T/other.err")"
[ -e "$T/other.csv" ] && fail "run with a foreign checkpoint wrote output"

# --- an attracting orbit in W with a band reaching past W.lo ---
"$PR" --plane phi --phi-lo -4.2 --phi-hi -4.19 --coarse 1 --max-depth 0 --no-timing -q --checkpoint none \
  --out "$T/straddle.csv" > /dev/null || fail "straddling-band box run failed"
/usr/bin/python3 - "$T/straddle.csv" <<'PY' || fail "straddling-band box not attracting_p1 with a band below -0.8"
import csv, sys
r = next(csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#")))
assert r["class"] == "attracting_p1", r["class"] + ": " + r["reason"]
lo, hi = (float.fromhex(x) for x in r["band"].split(":"))
olo, ohi = (float.fromhex(x) for x in r["orbit"].split(":"))
assert lo < -0.8 < olo and ohi < hi < -0.1, (lo, hi, olo, ohi)
PY
if [ -x "$BIN/fog-check" ]; then
  "$BIN/fog-check" "$T/straddle.csv" > "$T/straddle.chk" 2>&1 || { cat "$T/straddle.chk" >&2; fail "fog-check did not confirm the straddling-band row"; }
fi

# --- bad input: exit 2, message names the parameter ---
bad() {
  local want="$1"; shift
  "$PR" "$@" --out "$T/x.csv" > /dev/null 2> "$T/err"
  local rc=$?
  [ $rc -eq 2 ] || fail "'$*' exited $rc, want 2"
  grep -q -- "$want" "$T/err" || fail "'$*' message does not name $want: $(cat "$T/err")"
  [ -e "$T/x.csv" ] && fail "'$*' wrote output"
  return 0
}
bad coarse --coarse 0x4
bad coarse --coarse abc
bad max-depth --max-depth 11
bad p3-depth --p3-depth 11
bad undecided-depth --undecided-depth 11
bad tau-l --tau-l-lo 5 --tau-l-hi 2
bad shard --shard 3/3
bad w0 --w0 0.1
bad periods --periods 0,3
bad plane --plane xyz
bad phi-lo --phi-lo 1 --phi-hi 0 --plane phi
bad theta-reset --theta-reset 0.2
echo "regions.sh: all checks passed"
