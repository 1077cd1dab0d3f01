#!/usr/bin/env bash
# prove-cantor end to end (small size): the proof at the first search candidate with 4096 pieces
# must exit 0 and write a certificate that fog-check CONFIRMS; tampered copies must be rejected
# (exit 1 with a "not confirmed:" line); bad input to prove-cantor exits 2 naming the parameter.
# Usage: bash cantor.sh <bin-dir> <source-dir>. Exit 0 = pass.
set -u
[ $# -eq 2 ] || { echo "usage: cantor.sh <bin-dir> <source-dir>"; exit 2; }
BIN=$1 SRC=$2 T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
CAND="$SRC/proofs/data/cantor_candidates.json"
# candidate 11 of the committed search is tau_l = 5.45 (the report's headline parameters)
"$BIN/prove-cantor" --candidates "$CAND" --index 11 --pieces 4096 --certificate "$T/c.json" > "$T/p.log" 2>&1 \
  || { cat "$T/p.log"; fail "prove-cantor did not prove"; }
grep -q "tau_l=5.45 " "$T/p.log" || fail "candidate 11 is not tau_l = 5.45"
grep -q "^verdict: PROVEN" "$T/p.log" || fail "no PROVEN verdict"
grep -q "exits_freeze: the escapes land in" "$T/p.log" || { cat "$T/p.log"; fail "the escaped speeds are not proven to freeze"; }
"$BIN/fog-check" "$T/c.json" > "$T/a.log" 2>&1 || { cat "$T/a.log"; fail "fog-check did not confirm the cantor certificate"; }
grep -q "^CONFIRMED:" "$T/a.log" || fail "no CONFIRMED line"
if grep -q "^not confirmed" "$T/a.log"; then fail "not-confirmed line in an accepted run"; fi
echo "confirmed: $(grep -c '^confirmed:' "$T/a.log") checks"

n=0
tamper() {  # name python-code (edits j)
  python3 - "$T/c.json" "$T/t_$1.json" "$2" <<'PY' || fail "tamper script $1"
import json, sys, math
src, dst, code = sys.argv[1], sys.argv[2], sys.argv[3]
def h(x): return float.hex(x)
def f(s): return float.fromhex(s)
j = json.load(open(src))
exec(code)
json.dump(j, open(dst, "w"))
PY
  "$BIN/fog-check" "$T/t_$1.json" > "$T/t_$1.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { tail -5 "$T/t_$1.log"; fail "tampered '$1' not rejected (exit $rc, expected 1)"; }
  grep -q "^not confirmed: " "$T/t_$1.log" || fail "tampered '$1': no 'not confirmed:' line"
  echo "rejected: $1: $(grep -m1 '^not confirmed: ' "$T/t_$1.log" | cut -c1-150)"
  n=$((n + 1))
}
# a piece's f' enclosure narrowed to its upper end (the true f' is not inside)
tamper df_narrowed   'p = next(p for p in j["pieces"] if p[2] == "verified" and p[3] == 0); p[6] = p[7]'
# a piece's image moved by 1e-6 (outside the true image)
tamper f_moved       'p = j["pieces"][100]; p[4] = h(f(p[5]) + 1e-6); p[5] = h(f(p[5]) + 2e-6)'
# a removed piece declared removed in round 1 although it maps into the window's survivors
tamper round_changed 'p = next(p for p in j["pieces"] if p[2] == "verified" and p[3] >= 3); p[3] = 1'
# a survivor declared removed (the escape claim would then be false)
tamper survivor_removed 'p = next(p for p in j["pieces"] if p[3] == 0); p[3] = 2'
# dimension upper bound lowered, lower bound raised (each to the middle of the proven interval;
# it is about 0.006 wide), kappa narrowed, entropy raised
tamper dim_hi_low    'd = j["claims"]["dimension"]; d[1] = h(0.5 * (f(d[0]) + f(d[1])))'
tamper dim_lo_high   'd = j["claims"]["dimension"]; d[0] = h(0.5 * (f(d[0]) + f(d[1])))'
tamper kappa_narrow  'k = j["claims"]["kappa"]; k[1] = h(f(k[0]) + 1e-4)'
tamper entropy_high  'e = j["claims"]["log_entropy"]; e[0] = h(f(e[0]) + 0.01); e[1] = h(f(e[1]) + 0.01)'
tamper lambda_high   'j["claims"]["expansion_lambda"] = h(f(j["claims"]["expansion_lambda"]) * 1.5)'
# other parameters: the stated enclosures no longer contain the checker's
tamper tau_l_changed 'j["inputs"]["params"]["tau_l"] = "5.46"'
tamper unknown_check 'j["checks"]["hausdorff_dimension_exact"] = "proven"'
# the escapes-freeze claim: the segment shortened so that it misses the top of the images, the
# stated step bound lowered below what the freeze needs, the least number of steps raised
tamper exits_short   's = j["exits"]["segments"][-1]; s[1] = h(f(s[1]) - 1e-3)'
tamper exits_fast    'j["exits"]["max_steps"] = 1'
tamper exits_late    'j["exits"]["min_steps"] = j["exits"]["max_steps"]'
echo "rejected $n tampered certificates"

# malformed certificate: exit 2
python3 -c "import json,sys; j=json.load(open('$T/c.json')); del j['pieces']; json.dump(j, open('$T/m.json','w'))"
"$BIN/fog-check" "$T/m.json" > "$T/m.log" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "malformed certificate: exit $rc, expected 2"

# bad input to prove-cantor: exit 2, the parameter named
bad() {  # expected-word args...
  local word=$1; shift
  "$BIN/prove-cantor" "$@" > "$T/b.log" 2>&1; local rc=$?
  [ $rc -eq 2 ] || { cat "$T/b.log"; fail "prove-cantor $*: exit $rc, expected 2"; }
  grep -q -- "$word" "$T/b.log" || { cat "$T/b.log"; fail "prove-cantor $*: message does not name $word"; }
}
bad pieces --pieces 3
bad window --window-lo -0.38 --window-hi -0.42
bad window --window-lo -0.42
bad candidates --candidates "$T/none.json"
bad index --candidates "$CAND" --index 999
bad tau-l --tau-l -1
bad max-n --max-n 0
bad max-cross --max-cross -1
bad exit-steps --exit-steps 0
bad exit-pieces --exit-pieces 5
bad certificate --pieces 64 --certificate "$T/c.json/x/y.json"
# the candidate search (double): bad input exits 2 naming the flag; a tiny scan writes every parameter
sbad() {  # expected-word args...
  local word=$1; shift
  "$BIN/cantor_search" "$@" > "$T/s.log" 2>&1; local rc=$?
  [ $rc -eq 2 ] || { cat "$T/s.log"; fail "cantor_search $*: exit $rc, expected 2"; }
  grep -q -- "$word" "$T/s.log" || { cat "$T/s.log"; fail "cantor_search $*: message does not name $word"; }
}
sbad margin-lo --margin-lo 0
sbad tau-l-steps --tau-l-steps 0
sbad w-from --w-to 0.1
sbad samples --samples 5
"$BIN/cantor_search" --tau-l-from 5.45 --tau-l-to 5.45 --tau-l-steps 1 --samples 200 --max-steps 50 -o "$T/scan.csv" \
  --candidates-out "$T/cand.json" 2> /dev/null || fail "cantor_search tiny scan failed"
for k in "tau_r = 35" "phi = -pi/2" "margin_lo = 4e-04" "seed = 1"; do
  grep -q "^# $k" "$T/scan.csv" || fail "scan CSV header lacks '$k'"
done
grep -q '^5.45,.*,1,max escapes$' "$T/scan.csv" || { cat "$T/scan.csv"; fail "tau_l = 5.45 is not a candidate in the tiny scan"; }
echo "PASS"
