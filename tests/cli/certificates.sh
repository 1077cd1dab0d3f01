#!/usr/bin/env bash
# Certificates end to end: prove, check (IntervalMP), tamper, check rejection.
# Usage: bash certificates.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: certificates.sh <bin-dir>}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN/prove-periodic-orbit" --period 3 --certificate "$T/p3.json" > "$T/p3.log" 2>&1 || { cat "$T/p3.log"; fail "prove-periodic-orbit did not prove"; }
grep -q "verdict: PROVEN" "$T/p3.log" || fail "no PROVEN verdict in prove-periodic-orbit output"
"$BIN/prove-horseshoe" --certificate "$T/hs.json" > "$T/hs.log" 2>&1 || { cat "$T/hs.log"; fail "prove-horseshoe did not prove"; }
"$BIN/check-certificate" "$T/p3.json" > "$T/c1.log" 2>&1 || { cat "$T/c1.log"; fail "valid periodic-orbit certificate rejected"; }
"$BIN/check-certificate" "$T/hs.json" > "$T/c2.log" 2>&1 || { cat "$T/c2.log"; fail "valid covering certificate rejected"; }

# tamper: python rewrites one field, the checker must exit 1
tamper() {  # name src python-expression-on-j
  local name=$1 src=$2 expr=$3
  python3 - "$src" "$T/$name.json" "$expr" <<'PY' || fail "tamper script $name"
import json, sys
j = json.load(open(sys.argv[1]))
def nudge(h, k):   # move a hex-float end point by k * (its width scale)
    return float.hex(float.fromhex(h) + k)
exec(sys.argv[3])
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY
  "$BIN/check-certificate" "$T/$name.json" > "$T/$name.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { cat "$T/$name.log"; fail "tampered certificate '$name' not rejected (exit $rc)"; }
  grep -q "REJECTED" "$T/$name.log" || fail "no REJECTED line for '$name'"
}
# periodic orbit: shift E_1 by 1e-11 (5x its width) -> K(E) not inside E
tamper e1_shift "$T/p3.json" 'b = j["boxes"]["enclosure"][0]; j["boxes"]["enclosure"][0] = [nudge(b[0], 1e-11), nudge(b[1], 1e-11)]
j["boxes"]["uniqueness"][0] = j["boxes"]["uniqueness"][0]'
# periodic orbit: shrink E_2 to a point away from the orbit
tamper e2_point "$T/p3.json" 'b = j["boxes"]["enclosure"][1]; j["boxes"]["enclosure"][1] = [b[0], b[0]]'
# changed parameter
tamper tau_r "$T/p3.json" 'j["inputs"]["params"]["tau_r"] = "35.01"'
tamper phi "$T/p3.json" 'j["inputs"]["params"]["phi"] = "-1.5707"'
# wrong period claims
tamper minper "$T/p3.json" 'j["claims"]["minimal_period"] = 1'
tamper period "$T/p3.json" 'j["claims"]["period"] = 6'
tamper stab "$T/p3.json" 'j["claims"]["stability"] = "repelling"'
# multiplier narrowed to its midpoint: it still meets the re-computed enclosure but no longer
# contains it (a checker that only tests for intersection accepts this)
tamper mult_narrow "$T/p3.json" 'm = j["results"]["multiplier"]; c = float.hex((float.fromhex(m[0]) + float.fromhex(m[1])) / 2); j["results"]["multiplier"] = [c, c]'
# covering: extra claimed edge L -> L, inflated entropy claim, moved interval end, bad loop
tamper edge "$T/hs.json" 'j["claims"]["edges"][0][0] = 1'
tamper entropy "$T/hs.json" 'j["claims"]["log_entropy_lower"] = float.hex(0.5)'
tamper interval "$T/hs.json" 'b = j["intervals"][1]; j["intervals"][1] = [b[0], nudge(b[1], 3e-4)]'
tamper loop "$T/hs.json" 'j["claims"]["periods"][0]["loop"] = [1]'
# orbit count claim inflated
tamper count "$T/hs.json" 'j["claims"]["periods"][4]["orbit_count_lower_bound"] = "3"'
tamper hs_param "$T/hs.json" 'j["inputs"]["params"]["tau_l"] = "4.5"'

# bad input: exit code 2 with a one-line message
"$BIN/prove-periodic-orbit" --period 0 > /dev/null 2> "$T/err.log"; rc=$?
[ $rc -eq 2 ] || fail "--period 0 gave exit $rc, expected 2"
"$BIN/prove-horseshoe" --intervals "-0.3:-0.4" > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "bad --intervals gave exit $rc, expected 2"
"$BIN/check-certificate" "$T/does-not-exist.json" > /dev/null 2>&1; rc=$?
[ $rc -eq 1 ] || fail "missing certificate gave exit $rc, expected 1"
echo "certificates: all checks passed"
