#!/usr/bin/env bash
# fog step / fog orbit --model ip-nonlinear: the same JSON contract as the small-angle step (plus
# "model"), bad --model values are bad input (exit 2).
set -u
BIN="${1:?usage: $0 <bin-dir>}"
fail() { echo "FAIL: $*" >&2; exit 1; }
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
GUESS="$ROOT/proofs/data/cascade_guess.json"
lin=$("$BIN/fog" step --w -0.42 --json) || fail "fog step"
nl=$("$BIN/fog" step --model ip-nonlinear --w -0.42 --json) || fail "fog step --model ip-nonlinear"
python3 - "$lin" "$nl" <<'PY' || exit 1
import json, sys
lin, nl = json.loads(sys.argv[1]), json.loads(sys.argv[2])
assert nl["model"] == "ip-nonlinear", nl
assert set(nl) - {"model"} == set(lin), (sorted(nl), sorted(lin))
assert nl["status"] == "step" and nl["rigorous"] is False
# sin(theta) < theta for theta > 0 slows the fall: a different step, by ~1e-3 s here
assert 1e-4 < lin["T"] - nl["T"] < 1e-2, (lin["T"], nl["T"])
PY
"$BIN/fog" step --model ip-nonlinear --w -0.38 --json | grep -q '"status": "freeze"' || fail "w = -0.38 should freeze"
"$BIN/fog" orbit --model ip-nonlinear --w0 -0.433 -n 5 --json | grep -q '"model": "ip-nonlinear"' || fail "orbit"
"$BIN/fog" step --model bogus >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "--model bogus: exit $rc, expected 2"
# the nonlinear period-3 orbit (tau_l = 5, tau_r = 35, phi = -pi/2) through the one orbit engine,
# its certificate records the model and is re-checked; without the model key it is rejected (the
# boxes are not the small-angle orbit's)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
"$BIN/prove-periodic-orbit" --period 3 --model ip-nonlinear --certificate "$T/p3.json" > "$T/out" || { cat "$T/out"; fail "nonlinear period-3 proof"; }
grep -q "verdict: PROVEN: period-3 orbit.*minimal period 3, attracting" "$T/out" || fail "verdict: $(tail -1 "$T/out")"
grep -q '"model": "ip-nonlinear"' "$T/p3.json" || fail "certificate does not record the model"
"$BIN/check-certificate" "$T/p3.json" > "$T/chk" || { cat "$T/chk"; fail "check-certificate rejected the nonlinear certificate"; }
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); del j['inputs']['model']; json.dump(j, open(sys.argv[2],'w'))" "$T/p3.json" "$T/nomodel.json"
"$BIN/check-certificate" "$T/nomodel.json" > /dev/null 2>&1 && fail "a nonlinear certificate without its model was accepted"
# chaos survives: the golden-mean horseshoe of the nonlinear map (intervals from the untrusted auto
# search of prove-horseshoe --model ip-nonlinear); check-certificate has no nonlinear covering
# re-check yet and says so (exit 1, not a silent small-angle re-check)
"$BIN/prove-horseshoe" --model ip-nonlinear --certificate "$T/hs.json" \
  --intervals=-0x1.b4aa5ac3f82b2p-2:-0x1.9ecc37927179ep-2,-0x1.9ecc37927179ep-2:-0x1.8977ff38f51fep-2 \
  --edges '1>2,2>1,2>2' > "$T/hs" || { cat "$T/hs"; fail "nonlinear horseshoe"; }
grep -q "verdict: PROVEN: topological entropy >= 0.4812118250596" "$T/hs" || fail "horseshoe verdict"
grep -q '"model": "ip-nonlinear"' "$T/hs.json" || fail "covering certificate does not record the model"
"$BIN/check-certificate" "$T/hs.json" > "$T/hschk" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "model: 'ip-nonlinear'" "$T/hschk" || fail "check-certificate on a nonlinear covering: exit $rc"
# the cascade of the nonlinear map (prove-cascade --model ip-nonlinear, the same Krawczyk driver):
# phi_1 and phi_2 proven with transversality; they lie near, but provably not at, the small-angle
# phi_k (the small-angle enclosures from the same program without --model); the certificate records
# the model, the normal form is marked not claimed, and the same-code re-check refuses it
"$BIN/prove-cascade" --guess "$GUESS" --model ip-nonlinear --levels 2 --no-windows --quiet --out "$T/nlc.json" > "$T/nlc" || { cat "$T/nlc"; fail "nonlinear cascade"; }
"$BIN/prove-cascade" --guess "$GUESS" --levels 2 --no-windows --no-chaos --quiet --out "$T/lc.json" > /dev/null || fail "small-angle cascade"
python3 - "$T/nlc.json" "$T/lc.json" <<'PY' || exit 1
import json, sys
nl, lin = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert nl["inputs"]["model"] == "ip-nonlinear" and "model" not in lin["inputs"], nl["inputs"]
assert nl["all_proven"] is True
for a, b in zip(nl["levels"], lin["levels"]):
    assert a["proven"] and a["transversal"] and a["minimal_period"], a
    lo, hi = (float.fromhex(x) for x in a["phi"])
    llo, lhi = (float.fromhex(x) for x in b["phi"])
    assert hi - lo < 1e-9 and (hi < llo or lo > lhi), (a["phi"], b["phi"])
    assert abs(lo - llo) < 0.01, ("near the small-angle phi_k", lo, llo)
    s_lo, s_hi = (float.fromhex(x) for x in a["slope"])
    assert s_lo > 0 or s_hi < 0, a["slope"]
    assert a["normal_form"]["claimed"] is False, a
PY
"$BIN/check-certificate" "$T/nlc.json" > "$T/nlcchk" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "model: 'ip-nonlinear'" "$T/nlcchk" || fail "check-certificate on a nonlinear cascade: exit $rc"
"$BIN/prove-cascade" --guess "$GUESS" --model ip-nonlinear --mp-levels 1 > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "prove-cascade --model ip-nonlinear --mp-levels 1: exit $rc, expected 2"
"$BIN/prove-cascade" --model bogus > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "prove-cascade --model bogus: exit $rc, expected 2"
# fog fixed-points --model ip-nonlinear: the continuation's fold (the Fig. 10 threshold) lies in the
# bracket that an independent method gives: the tau_l grid of `fog maps --family tau_l` (sign
# changes of f(x) - x on a w grid, no continuation) between the last value without and the first
# with a fixed point in [-0.6, -0.3] rad/s; the CSV header records the model
"$BIN/fog" fixed-points --model ip-nonlinear -n 1 --q-min 3 --q-max 5 --x-min -0.6 --x-max -0.3 --seed-q 5 --seed-x 100 \
  --events "$T/fpe.csv" -o "$T/fp.csv" 2> /dev/null || fail "fog fixed-points --model ip-nonlinear"
grep -q "^# step_model = ip-nonlinear" "$T/fp.csv" || fail "fixed-points header does not record the model"
"$BIN/fog" maps --model ip-nonlinear --phi -1.57 --family tau_l --values 3.64,3.66,3.68,3.70,3.72,3.74 --max-n 1 \
  --w-from -0.6 --w-to -0.3 --w-steps 601 --crossings "$T/fc.csv" -o /dev/null || fail "fog maps --family tau_l"
python3 - "$T/fpe.csv" "$T/fc.csv" <<'PY' || exit 1
import csv, sys
rows = lambda p: list(csv.DictReader(l for l in open(p) if not l.startswith("#")))
folds = [float(r["tau_l"]) for r in rows(sys.argv[1]) if r["event"] == "fold"]
assert len(folds) == 1, folds
have = sorted({float(r["tau_l"]) for r in rows(sys.argv[2]) if r["n"] == "1" and -0.6 <= float(r["w"]) <= -0.3})
grid = [3.64, 3.66, 3.68, 3.70, 3.72, 3.74]
first = have[0]
prev = grid[grid.index(first) - 1]
assert first not in grid[:1] and prev < folds[0] <= first, (folds, have)
PY
"$BIN/fog" fixed-points --model bogus > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "fog fixed-points --model bogus: exit $rc, expected 2"
# fog simulate --stance-model ip-nonlinear (time domain, odeint dopri5 with event location): its
# first heel strike from (0.1, -0.42) is the one of the proven nonlinear step (prove-step encloses T
# and f; a different method), not the small-angle one; the closed form refuses the option
"$BIN/prove-step" --model ip-nonlinear --w -0.42 --certificate "$T/st.json" > /dev/null || fail "prove-step nonlinear point"
"$BIN/fog" simulate --stance-model ip-nonlinear --theta0 0.1 --omega0 -0.42 --t-end 0.8 --json > "$T/sim.json" || fail "simulate --stance-model ip-nonlinear"
"$BIN/fog" simulate --theta0 0.1 --omega0 -0.42 --t-end 0.8 --json > "$T/siml.json" || fail "simulate"
python3 - "$T/sim.json" "$T/siml.json" "$T/st.json" <<'PY' || exit 1
import json, sys
nl, lin, st = (json.load(open(p)) for p in sys.argv[1:4])
assert nl["params"]["stance_model"] == "ip-nonlinear" and "stance_model" not in lin["params"], nl["params"]
T = [float.fromhex(x) for x in st["enclosures"]["T"]]
f = [float.fromhex(x) for x in st["enclosures"]["f"]]
e, el = nl["events"][0], lin["events"][0]
assert e["kind"] == "heel_strike" and el["kind"] == "heel_strike"
# odeint tolerances rtol 1e-10, atol 1e-12, event tolerance 1e-13 s
assert T[0] - 1e-9 <= e["t"] <= T[1] + 1e-9, (e["t"], T)
assert f[0] - 1e-9 <= e["after"][1] <= f[1] + 1e-9, (e["after"], f)
assert abs(el["t"] - e["t"]) > 1e-4, (el["t"], e["t"])
PY
"$BIN/fog" simulate --stance-model ip-nonlinear --method closed-form > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "simulate --stance-model ip-nonlinear --method closed-form: exit $rc, expected 2"
"$BIN/fog" simulate --stance-model bogus > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "simulate --stance-model bogus: exit $rc, expected 2"
echo "nonlinear_model: ok"
