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
exit $fail
