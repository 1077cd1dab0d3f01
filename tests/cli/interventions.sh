#!/usr/bin/env bash
# fog interventions and prove-interventions: --help, bad input (exit 2 naming the flag and its
# range), the CSV header recording every parameter, output independent of --threads, shards
# merging to the unsharded run, kill -9 and resume, and the basin-boundary certificate at the
# defaults (its enclosure of w* must contain the mpmath value -0.46318250261859988621, computed
# independently on the closed-form flow; tests/test_interventions.cpp). Seconds.
# Usage: bash interventions.sh <bin-dir>
. "$(dirname "$0")/lib/checkpoint.sh"
set -u
BIN="${1:?usage: interventions.sh <bin-dir>}"
FOG="$BIN/fog"
PROVE="$BIN/prove-interventions"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

expect_error() {  # <prog> <name-in-message> <args...>
  local prog="$1" name="$2"
  shift 2
  local err rc
  err=$(timeout 30 "$prog" "$@" 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -eq 2 ] || { bad "$(basename "$prog") $* -> exit $rc (expected 2): $err"; return; }
  grep -qi -- "$name" <<<"$err" || bad "$(basename "$prog") $* -> message does not name '$name': $err"
}

"$FOG" interventions --help | grep -q -- "--intervention" || bad "fog interventions --help"
"$PROVE" --help | grep -q -- "--witness" || bad "prove-interventions --help"
expect_error "$FOG" intervention interventions -q
expect_error "$FOG" intervention interventions --intervention walk -q
expect_error "$FOG" steps interventions --intervention push-off --steps 0 -q
expect_error "$FOG" "w-hi" interventions --intervention push-off --w-hi 0.1 -q
expect_error "$FOG" "w-lo" interventions --intervention push-off --w-lo -0.01 --w-hi -0.02 -q
expect_error "$FOG" "tau_r in \[0" interventions --intervention push-off --from -5 -q
expect_error "$FOG" "theta_reset in \[-1" interventions --intervention step-length --to 0.1 -q
expect_error "$FOG" "f1=f2 in (0" interventions --intervention cadence --from 0 -q
expect_error "$FOG" "hip-rule" interventions --intervention step-length --hip-rule fixed -q
expect_error "$FOG" "from/to" interventions --intervention sway --from 0.3 -q
expect_error "$FOG" census interventions --intervention push-off --census 0 -q
expect_error "$FOG" fate-pieces interventions --intervention push-off --fate-pieces 1 -q
expect_error "$FOG" shard interventions --intervention push-off --shard 3/2 -q
expect_error "$FOG" clock interventions --intervention push-off --clock global -q
expect_error "$FOG" "w-lo" interventions --intervention push-off --w-lo nan -q
expect_error "$PROVE" "box-lo" --intervention push-off --box-lo 47 --box-hi 46
expect_error "$PROVE" "box-lo/box-hi" --intervention push-off --box-lo 47
expect_error "$PROVE" pieces --intervention push-off --box-lo 46 --box-hi 47 --pieces 0
expect_error "$PROVE" intervention --intervention sway --box-lo -1 --box-hi -0.5
expect_error "$PROVE" intervention --witness 46
expect_error "$PROVE" "w-hi" --w-hi 0.5
expect_error "$PROVE" "tau-r" --intervention push-off --box-lo -2 --box-hi 1
expect_error "$PROVE" threads --intervention push-off --box-lo 46.1 --box-hi 46.105 --threads -1

# prove-interventions: the sub-boxes on 1 or 2 threads give the same results (timings aside)
PB=(--intervention step-length --box-lo -0.0545 --box-hi -0.05448 --pieces 2)
"$PROVE" "${PB[@]}" --threads 1 --certificate "$T/p1.json" >"$T/p1.txt" 2>/dev/null || bad "prove-interventions step-length box (1 thread): $(cat "$T/p1.txt")"
"$PROVE" "${PB[@]}" --threads 2 --certificate "$T/p2.json" >"$T/p2.txt" 2>/dev/null || bad "prove-interventions step-length box (2 threads): $(cat "$T/p2.txt")"
python3 - "$T/p1.json" "$T/p2.json" <<'PY' || bad "prove-interventions results depend on --threads"
import json, sys
def strip(j):
    if isinstance(j, dict): return {k: strip(v) for k, v in j.items() if k not in ("seconds", "created_utc")}
    if isinstance(j, list): return [strip(v) for v in j]
    return j
a, b = (strip(json.load(open(f))) for f in sys.argv[1:3])
sys.exit(0 if a == b else 1)
PY

# a push-off sweep: header, rows, no NaN; threads and shards do not change the bytes
A=(interventions --intervention push-off --from 30 --to 51 --steps 4 --w-lo -2 --census 20 --fate-pieces 2000 -q)
"$FOG" "${A[@]}" --threads 1 -o "$T/a1.csv" || bad "push-off sweep"
"$FOG" "${A[@]}" --threads 2 -o "$T/a2.csv" || bad "push-off sweep (2 threads)"
cmp -s "$T/a1.csv" "$T/a2.csv" || bad "interventions output depends on --threads"
for key in "tau_r = swept" "tau_l = 5" "m = 70" "intervention = push-off" "parameter = tau_r" "w_lo = -2" \
  "w_hi = -0.02" "census = 20" "fate_pieces = 2000"; do
  grep -q "^# $key" "$T/a1.csv" || bad "interventions header lacks '# $key'"
done
grep -q "^index,tau_r,fast_lo,fast_hi,band_lo,band_hi,band_width,band_status,boundary_lo,boundary_hi,boundary_status," "$T/a1.csv" ||
  bad "interventions columns"
[ "$(grep -vc '^#' "$T/a1.csv")" -eq 5 ] || bad "interventions: expected 4 rows + column line"
grep -qi nan "$T/a1.csv" && bad "interventions output contains nan"
# tau_r = 51 is past the fold (46.02 .. 46.04): no boundary, every speed freezes or enters the band
grep -q "^3,51,.*,not_proven,not_asked,not_proven,proven,verified," "$T/a1.csv" || bad "tau_r = 51 row: $(grep '^3,' "$T/a1.csv")"
# tau_r = 30: the boundary is proven, the band below it
awk -F, '$1 == "0" && $8 == "proven" && $11 == "proven" && $6 < $9 {ok = 1} END {exit !ok}' "$T/a1.csv" ||
  bad "tau_r = 30 row: $(grep '^0,' "$T/a1.csv")"
"$FOG" "${A[@]}" --shard 0/2 -o "$T/s0.csv" && "$FOG" "${A[@]}" --shard 1/2 -o "$T/s1.csv" &&
  "$FOG" merge-shards "$T/s1.csv" "$T/s0.csv" -o "$T/m.csv" || bad "interventions shards"
cmp -s "$T/m.csv" "$T/a1.csv" || bad "merged interventions shards differ from the unsharded run"

# sway: every initial speed faster than the proven boundary enters the band, slower ones freeze or stay slow
"$FOG" interventions --intervention sway --from -1.2 --to -0.2 --steps 11 --w-lo -2 -q -o "$T/sw.csv" || bad "sway sweep"
awk -F, '$1 == "4" && $3 == "enters_band" {ok = 1} END {exit !ok}' "$T/sw.csv" || bad "sway: w0 = -0.8 should enter the band: $(grep '^4,' "$T/sw.csv")"
awk -F, '$1 == "8" && $3 == "freezes_or_stays_slow" {ok = 1} END {exit !ok}' "$T/sw.csv" || bad "sway: w0 = -0.4: $(grep '^8,' "$T/sw.csv")"
awk -F, '$1 == "0" && $3 == "safe_band" {ok = 1} END {exit !ok}' "$T/sw.csv" || bad "sway: w0 = -1.2 should lie in the band: $(grep '^0,' "$T/sw.csv")"

# kill -9 once a checkpoint holds a row, resume with another thread count: same bytes
R=(interventions --intervention cadence --from 0.9 --to 1.5 --steps 10 --w-lo -2 --census 200 --census-steps 4000 --fate-pieces 2000 -q)
kill_and_resume "$FOG" "$T" interventions 0.05 "${R[@]}" || fail=1

# the basin-boundary certificate at the defaults
"$PROVE" --w-lo -2 --certificate "$T/basin.json" >"$T/basin.txt" || bad "prove-interventions at the defaults: $(cat "$T/basin.txt")"
python3 - "$T/basin.json" <<'PY' || bad "basin certificate"
import json, sys
c = json.load(open(sys.argv[1]))
assert c["kind"] == "basin_boundary" and c["schema_version"] == 2 and c["verdict"] == "proven", c["verdict"]
r = c["results"][0]
lo, hi = (float.fromhex(x) for x in r["boundary"]["enclosure"][0])
assert lo <= -0.46318250261859988621 <= hi, (lo, hi)
for k in ("boundary", "band", "fast_side", "slow_side"):
    assert c["checks"][k] == "proven", k
J = [float.fromhex(x) for x in r["band"]["J"][0]]
assert J[1] < lo, J
PY
# a claim that is false is not proven: no slow walking at the defaults (slow walking exists there)
"$PROVE" --intervention push-off --box-lo 35 --box-hi 35 --w-lo -2 >"$T/np.txt"
[ $? -eq 1 ] || bad "prove-interventions: no slow walking at tau_r = 35 must not be proven: $(cat "$T/np.txt")"

[ "$fail" -eq 0 ] && echo "interventions.sh: all checks passed"
exit "$fail"
