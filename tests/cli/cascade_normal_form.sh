#!/usr/bin/env bash
# prove-cascade's flip normal form: the certificate entry "normal_form" is written, re-verified by the one
# cascade checker (prove-cascade --check and check-certificate, a same-code MPFI re-run), and a tampered entry
# (c interval not containing the recomputed c, or a flag that the stored c does not support) is rejected.
# Usage: bash cascade_normal_form.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: cascade_normal_form.sh <bin-dir>}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN/prove-cascade" --quiet --no-chaos --no-windows --levels 3 --guess "$SRC/proofs/data/cascade_guess.json" \
  --out "$T/c.json" > "$T/p.log" 2>&1 || { cat "$T/p.log"; fail "prove-cascade --levels 3 did not prove"; }
[ "$(grep -c 'genuine (non-degenerate) flip, supercritical' "$T/p.log")" -eq 3 ] || { cat "$T/p.log"; fail "expected 3 genuine supercritical flips"; }
python3 - "$T/c.json" <<'PY' || fail "normal_form entries missing or malformed"
import json, sys
c = json.load(open(sys.argv[1]))
for L in c["levels"]:
    nf = L["normal_form"]
    lo, hi = (float.fromhex(v) for v in nf["c"])
    assert 0 < lo <= hi and nf["nondegenerate"] and nf["supercritical"], L["k"]
    for key in ("g1", "g2", "g3"):
        a, b = (float.fromhex(v) for v in nf[key])
        assert a <= b
    a, b = (float.fromhex(v) for v in nf["g1"])
    assert a <= -1 <= b
PY
"$BIN/prove-cascade" --check "$T/c.json" > "$T/k.log" 2>&1 || { cat "$T/k.log"; fail "valid certificate rejected"; }
[ "$(grep -c '^\[PASS\] level [0-9]* normal_form' "$T/k.log")" -eq 3 ] || { cat "$T/k.log"; fail "normal form not re-verified"; }
"$BIN/check-certificate" "$T/c.json" > "$T/i.log" 2>&1 || { cat "$T/i.log"; fail "check-certificate rejected a valid certificate"; }
[ "$(grep -c '^\[PASS\] level [0-9]* normal_form' "$T/i.log")" -eq 3 ] || { cat "$T/i.log"; fail "check-certificate did not re-verify 3 normal forms"; }

tamper() {  # name python-statement-on-j
  python3 - "$T/c.json" "$T/$1.json" "$2" <<'PY' || fail "tamper script $1"
import json, sys
j = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY
  "$BIN/prove-cascade" --check "$T/$1.json" > "$T/$1.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { cat "$T/$1.log"; fail "tampered certificate '$1' not rejected (exit $rc)"; }
  grep -q "^\[FAIL\] level [0-9]* normal_form" "$T/$1.log" || { cat "$T/$1.log"; fail "no normal_form [FAIL] line for '$1'"; }
  "$BIN/check-certificate" "$T/$1.json" > "$T/$1.i.log" 2>&1
  rc=$?
  [ $rc -ne 0 ] || { cat "$T/$1.i.log"; fail "check-certificate accepted tampered certificate '$1'"; }
  grep -q "^\[FAIL\] level [0-9]* normal_form" "$T/$1.i.log" || { cat "$T/$1.i.log"; fail "check-certificate: no normal_form [FAIL] for '$1'"; }
}
# c narrowed to a point above the true value
tamper narrow_c 'nf = j["levels"][1]["normal_form"]; v = float.fromhex(nf["c"][1]) * 1.001; nf["c"] = [v.hex(), v.hex()]'
# sign flipped: c claimed negative
tamper negative_c 'nf = j["levels"][0]["normal_form"]; lo, hi = nf["c"]; nf["c"] = [(-float.fromhex(hi)).hex(), (-float.fromhex(lo)).hex()]'
# claims non-degenerate with a stored c that straddles 0 (contains the recomputed c)
tamper straddle 'nf = j["levels"][2]["normal_form"]; nf["c"] = [(-1.0).hex(), (2 * float.fromhex(nf["c"][1])).hex()]'
echo "PASS"
