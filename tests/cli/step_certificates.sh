#!/usr/bin/env bash
# prove-step certificates are re-verified by the independent checker (check-certificate, MPFI at
# 128 bits), and tampered ones are rejected. Usage: bash step_certificates.sh <bin-dir>
set -u
BIN="$1"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fail=0
ok()  { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }
accept() { if "$BIN/check-certificate" "$1" > "$T/out.txt" 2>&1; then ok "accepted $2"; else bad "rejected $2"; cat "$T/out.txt"; fi; }
rejects() { if "$BIN/check-certificate" "$1" > "$T/out.txt" 2>&1; then bad "accepted tampered $2"; cat "$T/out.txt"; else grep -q "REJECTED" "$T/out.txt" && ok "rejected $2" || { bad "no REJECTED line for $2"; cat "$T/out.txt"; }; fi; }
PY=/usr/bin/python3

"$BIN/prove-step" --w -0.42 --certificate "$T/point.json" > /dev/null || bad "prove-step point"
"$BIN/prove-step" --w -0.42 --w-hi -0.419 --certificate "$T/box.json" > /dev/null || bad "prove-step box"
"$BIN/prove-step" --w -0.42 --tau-l 5 --tau-l-hi 5.0001 --certificate "$T/pbox.json" > /dev/null || bad "prove-step parameter box"
"$BIN/prove-step" --w -0.05 --certificate "$T/freeze.json" > /dev/null || bad "prove-step freeze"
"$BIN/prove-step" --w -0.42 --precision 160 --certificate "$T/mp.json" > /dev/null || bad "prove-step MP"
for c in point box pbox freeze mp; do accept "$T/$c.json" "$c certificate"; done

# tampering: f enclosure replaced by T's; tau_r changed; verdict of a step claimed as freeze;
# a freeze claimed as a verified step; f enclosure shrunk to its lower end point.
$PY - "$T" <<'PYEOF'
import json, sys, os
d = sys.argv[1]
def edit(src, dst, fn):
    j = json.load(open(os.path.join(d, src))); fn(j); json.dump(j, open(os.path.join(d, dst), "w"))
edit("point.json", "t1.json", lambda j: j["enclosures"].__setitem__("f", j["enclosures"]["T"]))
edit("point.json", "t2.json", lambda j: j["inputs"]["params"].__setitem__("tau_r", "35.01"))
edit("point.json", "t3.json", lambda j: j.__setitem__("verdict", "freezes"))
def t4(j):
    j["verdict"] = "verified"; j["enclosures"] = {k: ["-0x1p-1", "-0x1p-2"] for k in ("T", "f", "df_dw", "dT_dw")}
edit("freeze.json", "t4.json", t4)
edit("point.json", "t5.json", lambda j: j["enclosures"].__setitem__("f", [j["enclosures"]["f"][0], j["enclosures"]["f"][0]]))
edit("box.json", "t6.json", lambda j: j["inputs"].__setitem__("w_hi", "-0.41"))
PYEOF
rejects "$T/t1.json" "f enclosure swapped"
rejects "$T/t2.json" "changed tau_r"
rejects "$T/t3.json" "step claimed as freeze"
rejects "$T/t4.json" "freeze claimed as step"
rejects "$T/t5.json" "point f enclosure"
rejects "$T/t6.json" "widened w box"

# the freezing boundary as a certificate (prove-step --freezing-boundary), small-angle and
# nonlinear: the bracket [a, b] is re-proven by check-certificate; the nonlinear bracket is checked
# against an independent classical RK4 integration of Eq. (10) (h = 2e-4 s, written here): 1e-6 rad/s
# below a the walker steps, 1e-6 above b it freezes; swapped outcomes are rejected
"$BIN/prove-step" --freezing-boundary --w -0.42 --w-hi -0.36 --boundary-tol 1e-8 --certificate "$T/fb.json" > /dev/null || bad "prove-step --freezing-boundary"
"$BIN/prove-step" --model ip-nonlinear --freezing-boundary --w -0.42 --w-hi -0.36 --boundary-tol 1e-8 --certificate "$T/fbnl.json" > "$T/fbnl.txt" || bad "prove-step --model ip-nonlinear --freezing-boundary"
grep -q "verdict: proven: freezing boundary in" "$T/fbnl.txt" || bad "nonlinear boundary verdict"
accept "$T/fb.json" "freezing-boundary certificate"
accept "$T/fbnl.json" "nonlinear freezing-boundary certificate"
"$BIN/prove-step" --model ip-nonlinear --w -0.42 --w-hi -0.419 --certificate "$T/nlbox.json" > /dev/null || bad "prove-step --model ip-nonlinear box"
accept "$T/nlbox.json" "nonlinear step certificate"
$PY - "$T" <<'PYEOF' || bad "nonlinear boundary against the RK4 reference"
import json, math, os, sys
d = sys.argv[1]
j = json.load(open(os.path.join(d, "fbnl.json")))
assert j["inputs"]["model"] == "ip-nonlinear" and j["verdict"] == "freezing_boundary", j
a, b = (float.fromhex(x) for x in j["boundary"])
assert a < b and b - a <= 1e-8, (a, b)
lin = json.load(open(os.path.join(d, "fb.json")))
al, bl = (float.fromhex(x) for x in lin["boundary"])
assert a - bl > 1e-4, ("the nonlinear boundary is distinct from the small-angle one (1.7e-4 rad/s slower)", a, b, al, bl)
g, l, m, tr, tl, tR = 9.8, 0.6, 70.0, -0.1, 5.0, 35.0
k2, A, B, W, phi = g / l, tl / (m * l * l), tR * math.sin(-2 * tr) / (m * l), 2 * math.pi, -math.pi / 2
def fate(w, h=2e-4):
    t, x, o = 0.0, -tr, w
    def f(t, x, o): return o, k2 * math.sin(x) + A * (math.sin(W * t + phi) + 1) - B * (math.sin(W * t) + 1)
    while t < 5:
        k1 = f(t, x, o); k2_ = f(t + h / 2, x + h / 2 * k1[0], o + h / 2 * k1[1])
        k3 = f(t + h / 2, x + h / 2 * k2_[0], o + h / 2 * k2_[1]); k4 = f(t + h, x + h * k3[0], o + h * k3[1])
        x += h / 6 * (k1[0] + 2 * k2_[0] + 2 * k3[0] + k4[0]); o += h / 6 * (k1[1] + 2 * k2_[1] + 2 * k3[1] + k4[1]); t += h
        if x <= tr: return "step"
        if o >= 0: return "freeze"
assert fate(a - 1e-6) == "step" and fate(b + 1e-6) == "freeze", (a, b)
PYEOF
$PY - "$T" <<'PYEOF'
import json, sys, os
d = sys.argv[1]
j = json.load(open(os.path.join(d, "fbnl.json"))); j["outcome_a"], j["outcome_b"] = j["outcome_b"], j["outcome_a"]
json.dump(j, open(os.path.join(d, "t7.json"), "w"))
j = json.load(open(os.path.join(d, "fbnl.json"))); del j["inputs"]["model"]
json.dump(j, open(os.path.join(d, "t8.json"), "w"))
PYEOF
rejects "$T/t7.json" "swapped boundary outcomes"
rejects "$T/t8.json" "nonlinear bracket without its model"
"$BIN/prove-step" --freezing-boundary --w -0.42 > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || bad "--freezing-boundary without --w-hi: exit $rc, expected 2"
"$BIN/prove-step" --model ip-nonlinear --precision 100 --w -0.42 > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || bad "--model ip-nonlinear --precision: exit $rc, expected 2"
exit $fail
