#!/usr/bin/env bash
# Cascade certificates end to end: prove-cascade writes a fresh certificate (3 levels, their
# windows, one horseshoe), the independent checker check-certificate (IntervalMP, 128 bits) accepts
# it, and rejects every tampered copy (exit 1, the failing item
# named). The tamperings change one claim each to a value that is false (a phi interval off its
# box, a multiplier that excludes the true one, a changed exact phase / parameter ...), so a
# checker that stopped checking that claim would accept it and this test would fail.
# The committed k = 6 certificate is checked by cascade_certificate_k6.sh.
# Usage: bash cascade_certificates.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: cascade_certificates.sh <bin-dir>}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# a quick guess: the committed candidates, one (fast, n = 4) horseshoe, no region tiling
"$PY" - "$ROOT/proofs/data/cascade_guess.json" "$T/guess.json" <<'PY' || fail "guess file"
import json, sys
g = json.load(open(sys.argv[1]))
g["chaos"] = [c for c in g["chaos"] if c["phi"] == "-1.3725"]
assert len(g["chaos"]) == 1
g.pop("regions", None)
json.dump(g, open(sys.argv[2], "w"))
PY
"$BIN/prove-cascade" --guess "$T/guess.json" --levels 3 --out "$T/c.json" --quiet > "$T/prove.log" 2>&1 \
  || { cat "$T/prove.log"; fail "prove-cascade --levels 3 did not prove"; }
"$BIN/check-certificate" "$T/c.json" > "$T/ok.log" 2>&1 || { cat "$T/ok.log"; fail "valid cascade certificate rejected"; }
grep -q "^ACCEPTED" "$T/ok.log" || fail "no ACCEPTED line"
for item in "level 1" "level 2" "level 3" "window 0" "window 1" "window 2" "delta_2" "chaos phi=-1.3725"; do
  grep -q "^\[PASS\] $item:" "$T/ok.log" || { cat "$T/ok.log"; fail "no [PASS] line for $item"; }
done

# tamper: python rewrites the certificate, the checker must exit 1 and name the failing item
tamper() {  # name expected-failing-item python-code-on-j
  local name=$1 item=$2 expr=$3
  "$PY" - "$T/c.json" "$T/$name.json" "$expr" <<'PY' || fail "tamper script $name"
import json, sys
j = json.load(open(sys.argv[1]))
h = float.fromhex
x = float.hex
def level(k): return next(L for L in j["levels"] if L["k"] == k)
def window(w): return next(W for W in j["windows"] if W["window"] == w)
exec(sys.argv[3])
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY
  "$BIN/check-certificate" "$T/$name.json" > "$T/$name.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { cat "$T/$name.log"; fail "tampered certificate '$name' not rejected (exit $rc)"; }
  grep -q "^REJECTED" "$T/$name.log" || fail "no REJECTED line for '$name'"
  grep -q "^\[FAIL\] $item:" "$T/$name.log" || { cat "$T/$name.log"; fail "'$name': no [FAIL] line for $item"; }
}
# level 2: stored phi moved just above its box (the box's phi component is untouched)
tamper phi_off_box "level 2" 'L = level(2); lo, hi = h(L["box"][-1][0]), h(L["box"][-1][1]); w = hi - lo
L["phi"] = [x(hi + w), x(hi + 2 * w)]'
# level 3: x_0 box narrowed to its lower eighth (the orbit point lies near the middle)
tamper box_narrow "level 3" 'b = level(3)["box"][0]; lo, hi = h(b[0]), h(b[1]); b[1] = x(lo + (hi - lo) / 8)'
# level 2: stated slope narrowed to its lower 1/1000 (the true slope lies near the middle)
tamper slope "level 2" 's = level(2)["slope"]; lo, hi = h(s[0]), h(s[1]); s[1] = x(lo + (hi - lo) / 1000)'
# window 1: multiplier moved by 1e-9 (its width is ~4e-11): excludes the true multiplier
tamper window_mult "window 1" 'm = window(1)["multiplier"]; m[0], m[1] = x(h(m[0]) + 1e-9), x(h(m[1]) + 1e-9)'
# window 2: exact phase changed in the 8th digit (the orbit moves far outside its box)
tamper window_phase "window 2" 'W = window(2); assert W["phi"] == "-1.29861182999172"; W["phi"] = "-1.29861183"'
# delta_2: stated interval cut to its upper half
tamper delta "delta_2" 'd = j["deltas"][0]["delta"]; lo, hi = h(d[0]), h(d[1]); d[0] = x(0.5 * (lo + hi))'
# horseshoe: u2m moved to the middle of I1 (f^n(u2m) > u3 fails), u3 moved, n changed
tamper hs_u2m "chaos phi=-1.3725" 'C = j["chaos"][0]; C["u2m"] = x(0.5 * (h(C["u1"]) + h(C["u2m"])))'
tamper hs_u3 "chaos phi=-1.3725" 'C = j["chaos"][0]; C["u3"] = x(h(C["u3"]) + 0.5 * (h(C["u3"]) - h(C["u2p"])))'
tamper hs_n "chaos phi=-1.3725" 'j["chaos"][0]["n"] = 2'
# horseshoe: entropy bound one ulp above log(2)/4 (log 2 = 0x1.62e42fefa39ef357...p-1)
tamper hs_entropy "chaos phi=-1.3725" 'C = j["chaos"][0]; assert C["entropy_lower_bound"] == "0x1.62e42fefa39efp-3"
C["entropy_lower_bound"] = "0x1.62e42fefa39f0p-3"'
# horseshoe: stated image of u1 moved off the true value
tamper hs_image "chaos phi=-1.3725" 'b = j["chaos"][0]["images"]["f^n(u1)"]; b[0], b[1] = x(h(b[0]) - 1e-9), x(h(b[1]) - 1e-9)'
# parameter text: every level fails
tamper tau_r "level 1" 'assert j["inputs"]["params"]["tau_r"] == "35"; j["inputs"]["params"]["tau_r"] = "36"'
# consistency: a level not claimed proven, all_proven false
tamper unproven "level 3" 'level(3)["proven"] = False'
tamper all_proven "all_proven" 'j["all_proven"] = False'

# an unknown per-level field (a future claim) is noted, never a rejection
"$PY" -c 'import json, sys; j = json.load(open(sys.argv[1])); j["levels"][1]["future_claim"] = {"a": 1}; j["levels"][0]["extra"] = 2
json.dump(j, open(sys.argv[2], "w"))' "$T/c.json" "$T/nf.json" || fail "unknown-key script"
"$BIN/check-certificate" "$T/nf.json" > "$T/nf.log" 2>&1 || { cat "$T/nf.log"; fail "unknown keys made the checker reject"; }
grep -q "^\[NOTE\] level 2: field 'future_claim'" "$T/nf.log" || { cat "$T/nf.log"; fail "no [NOTE] for the unknown key"; }

echo "cascade_certificates: all checks passed"
