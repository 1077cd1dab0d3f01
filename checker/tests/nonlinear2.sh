#!/usr/bin/env bash
# fog-check on the NONLINEAR step, freezing-boundary and cascade certificates (inputs.model =
# "ip-nonlinear", Eq. 10 with sin(theta)), made at test time by prove-step and prove-cascade:
#   * nonlinear step certificates (a point, a w box, a freeze) are CONFIRMED by fog-check's own
#     validated integrator; tampered copies are rejected;
#   * freezing_boundary certificates (both models) are CONFIRMED; then fog-check's own outcome at single
#     doubles narrows the nonlinear bracket to two ADJACENT doubles lo < hi (lo steps, hi freezes,
#     each confirmed by fog-check as a one-ulp bracket certificate); the same bracket moved one ulp
#     the unsafe way (either direction) must be rejected, as must a swapped bracket, swapped outcomes
#     and the model switched to "ip";
#   * the nonlinear cascade (prove-cascade --levels 2: phi_1, phi_2 with transversality, and the
#     windows) is CONFIRMED through the extended Krawczyk system with the checker's phase and second
#     derivatives; tampered copies are rejected.
# Rejected = exit 1 with a "not confirmed:" line (exit 2 and a message naming the field for malformed
# input). Usage: bash nonlinear2.sh <bin-dir> <source-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: nonlinear2.sh <bin-dir> <source-dir>}
SRC=${2:?usage: nonlinear2.sh <bin-dir> <source-dir>}
. "$(dirname "$0")/tamper_lib.sh"   # T, fail, CHECK, gen, tamper
NL="--model ip-nonlinear"
gen nstep  "$BIN/prove-step" $NL --w -0.42 --certificate "$T/nstep.json"
gen nbox   "$BIN/prove-step" $NL --w -0.43 --w-hi -0.42 --certificate "$T/nbox.json"
gen nfrz   "$BIN/prove-step" $NL --w -0.1 --certificate "$T/nfrz.json"
gen nfb    "$BIN/prove-step" $NL --freezing-boundary --w -0.4 --w-hi -0.1 --certificate "$T/nfb.json"
gen lfb    "$BIN/prove-step" --freezing-boundary --w -0.4 --w-hi -0.1 --certificate "$T/lfb.json"
(cd "$SRC" && "$BIN/prove-cascade" $NL --levels 2 --out "$T/ncas.json") > "$T/ncas.log" 2>&1 ||
  { cat "$T/ncas.log"; fail "prove-cascade --model ip-nonlinear --levels 2 did not prove"; }
# five levels (period 16 at phi_5): the prover's Krawczyk box is tighter than the checker's
# enclosures allow (K(X) pokes out of X), so fog-check narrows B <- K(B) meet B first
(cd "$SRC" && "$BIN/prove-cascade" $NL --levels 5 --no-windows --no-chaos --out "$T/ncas5.json") > "$T/ncas5.log" 2>&1 ||
  { cat "$T/ncas5.log"; fail "prove-cascade --model ip-nonlinear --levels 5 did not prove"; }

for f in nstep nbox nfrz nfb lfb ncas ncas5; do
  "$CHECK" "$T/$f.json" > "$T/acc_$f.log" 2>&1 || { cat "$T/acc_$f.log"; fail "untampered $f.json not confirmed"; }
  grep -q "^CONFIRMED:" "$T/acc_$f.log" || fail "no CONFIRMED line for $f.json"
  if grep -q "^not confirmed" "$T/acc_$f.log"; then fail "not-confirmed line in an accepted run ($f.json)"; fi
  echo "confirmed: $f.json"
done
grep -q '"model": "ip-nonlinear"' "$T/nfb.json" || fail "nfb.json is not a nonlinear certificate"
grep -q "^confirmed: level 2: " "$T/acc_ncas.log" || fail "level 2 of the nonlinear cascade not confirmed"
grep -q "^confirmed: level 5: " "$T/acc_ncas5.log" || fail "level 5 of the nonlinear cascade not confirmed"
grep -q "^confirmed: level 5: .*rounds of B <- K(B) meet B" "$T/acc_ncas5.log" &&
  echo "level 5: confirmed after narrowing the stated box by the Krawczyk iteration"


# ---- nonlinear steps
tamper nstep_w_enclosure_ulp "$T/nstep.json" 1 'j["w_enclosure"][0] = ulp_up(j["w_enclosure"][0])   # the exact -0.42 falls outside'
tamper nstep_model_ip        "$T/nstep.json" 1 'j["inputs"]["model"] = "ip"   # small-angle T = 0.7393 is outside the stated 0.7384'
tamper nstep_model_dropped   "$T/nstep.json" 1 'del j["inputs"]["model"]'
tamper nstep_dT_point        "$T/nstep.json" 1 'e = j["enclosures"]["dT_dw"]; j["enclosures"]["dT_dw"] = [e[0], e[0]]'
tamper nstep_tau_r           "$T/nstep.json" 1 'j["inputs"]["params"]["tau_r"] = "35.01"'
tamper nbox_f_hi_inward      "$T/nbox.json"  1 'e = j["enclosures"]["f"]; j["enclosures"]["f"] = [e[0], float.hex(-0.40)]   # f(-0.43) is about -0.41'
tamper nfrz_into_walking     "$T/nfrz.json"  1 'j["w_enclosure"][0] = float.hex(-0.42)   # -0.42 steps'
tamper nfrz_model_ip         "$T/nfrz.json"  1 'j["inputs"]["model"] = "ip"'
tamper nfrz_window_moved     "$T/nfrz.json"  1 'e = j["enclosures"]["t_freeze_window"]; j["enclosures"]["t_freeze_window"] = [e[1], ulp_up(e[1])]'

# ---- freezing boundary: fog-check's own outcome at single doubles narrows the nonlinear bracket to
# two adjacent doubles (each step of the bisection is a one-end-moved bracket certificate that
# fog-check must confirm or reject; an undecided point stops the test)
python3 - "$T/nfb.json" "$T" "$CHECK" > "$T/ulp.log" 2>&1 <<'PY' || { cat "$T/ulp.log"; fail "one-ulp bracket search"; }
import json, sys, math, subprocess, copy
src, T, check = sys.argv[1], sys.argv[2], sys.argv[3]
j0 = json.load(open(src))
assert j0["outcome_a"] == "verified" and j0["outcome_b"] == "freezes", "expected a stepping a and a freezing b"
a, b = (float.fromhex(x) for x in j0["boundary"])
def cert(lo, hi):
    j = copy.deepcopy(j0)
    j["boundary"] = [float.hex(lo), float.hex(hi)]
    j["boundary_decimal"] = [repr(lo), repr(hi)]
    return j
def confirmed(lo, hi, name):
    p = f"{T}/{name}.json"
    json.dump(cert(lo, hi), open(p, "w"), indent=1)
    return subprocess.run([check, p], capture_output=True).returncode == 0
runs = 0
while math.nextafter(a, math.inf) < b:
    m = a + (b - a) / 2
    if m <= a or m >= b: m = math.nextafter(a, math.inf)
    runs += 1
    if confirmed(m, b, "probe"): a = m          # m steps
    elif confirmed(a, m, "probe"): b = m        # m freezes
    else: sys.exit(f"undecided at {m.hex()} (bracket [{a.hex()}, {b.hex()}])")
assert math.nextafter(a, math.inf) == b
json.dump(cert(a, b), open(f"{T}/nfb1.json", "w"), indent=1)
print(f"one-ulp bracket [{a.hex()}, {b.hex()}] = [{a!r}, {b!r}] after {runs} bisections")
PY
cat "$T/ulp.log"
"$CHECK" "$T/nfb1.json" > "$T/acc_nfb1.log" 2>&1 || { cat "$T/acc_nfb1.log"; fail "the one-ulp nonlinear bracket is not confirmed"; }
echo "confirmed: nfb1.json (the nonlinear freezing boundary to one ulp)"
tamper nfb1_moved_ulp_up     "$T/nfb1.json" 1 'j["boundary"] = [j["boundary"][1], ulp_up(j["boundary"][1])]; j.pop("boundary_decimal")   # claims hi steps: it freezes'
tamper nfb1_moved_ulp_down   "$T/nfb1.json" 1 'j["boundary"] = [ulp_down(j["boundary"][0]), j["boundary"][0]]; j.pop("boundary_decimal")   # claims lo freezes: it steps'
tamper nfb1_a_one_ulp_in     "$T/nfb1.json" 1 'j["boundary"][0] = ulp_up(j["boundary"][0]); j.pop("boundary_decimal")   # a = b'
tamper nfb_ends_swapped      "$T/nfb.json"  1 'j["boundary"] = j["boundary"][::-1]; j["boundary_decimal"] = j["boundary_decimal"][::-1]'
tamper nfb_outcomes_swapped  "$T/nfb.json"  1 'j["outcome_a"], j["outcome_b"] = j["outcome_b"], j["outcome_a"]'
tamper nfb_model_ip          "$T/nfb.json"  1 'j["inputs"]["model"] = "ip"   # the small-angle boundary is at -0.38031'
tamper nfb_decimal           "$T/nfb.json"  1 'j["boundary_decimal"][0] = "-0.38"'
tamper nfb_outside_search    "$T/nfb.json"  1 'j["inputs"]["w_hi"] = "-0.39"'
tamper nfb_outcome_unknown   "$T/nfb.json"  2 'j["outcome_a"] = "steps"' outcome_a
tamper lfb_model_nonlinear   "$T/lfb.json"  1 'j["inputs"]["model"] = "ip-nonlinear"   # the nonlinear boundary is at -0.38014'
tamper lfb_ends_swapped      "$T/lfb.json"  1 'j["boundary"] = j["boundary"][::-1]; j["boundary_decimal"] = j["boundary_decimal"][::-1]'
tamper lfb_shifted_by_width  "$T/lfb.json"  1 'a, b = (float.fromhex(x) for x in j["boundary"]); j["boundary"] = [float.hex(b), float.hex(2 * b - a)]; j.pop("boundary_decimal")'

# ---- nonlinear cascade: phi_1's lower end moved to one ulp above the checker's own phi_1 enclosure
# (printed by the untampered run), so the true phi_1 falls outside
PHI1_HI=$(sed -n 's/^confirmed: level 1: .* at phi_1 in \[[^,]*, \([^]]*\)\].*/\1/p' "$T/acc_ncas.log")
[ -n "$PHI1_HI" ] || fail "no phi_1 enclosure in the checker's output"
tamper ncas_phi1_past_ulp    "$T/ncas.json" 1 "j['levels'][0]['phi'][0] = ulp_up(float.hex(math.nextafter(float('$PHI1_HI'), math.inf)))"
tamper ncas_model_ip         "$T/ncas.json" 1 'j["inputs"]["model"] = "ip"   # the small-angle phi_k are elsewhere'
tamper ncas_slope_point      "$T/ncas.json" 1 's = j["levels"][1]["slope"]; j["levels"][1]["slope"] = [s[0], s[0]]'
tamper ncas_phi2_decimal     "$T/ncas.json" 1 'j["levels"][1]["phi_decimal"] = ["-1.2495980515", "-1.2495980514"]'
tamper ncas_window_phase     "$T/ncas.json" 1 'j["windows"][1]["phi"] = "-0.9"   # outside (phi_2, phi_1) is not the claim; -0.9 is inside, but a period-2 orbit there is not the stored one'
tamper ncas_tau_l            "$T/ncas.json" 1 'j["inputs"]["params"]["tau_l"] = "5.05"'
tamper ncas_nf_claimed       "$T/ncas.json" 1 'j["levels"][0]["normal_form"] = {"c": ["0x1p-10", "0x1p-9"], "nondegenerate": True, "supercritical": True}'
tamper ncas_phi_swapped      "$T/ncas.json" 2 'p = j["levels"][0]["phi"]; j["levels"][0]["phi"] = p[::-1]' "level 1.phi"
# level 5's box moved by four of its widths in one orbit component: the zero is no longer inside it
tamper ncas5_box_moved       "$T/ncas5.json" 1 'b = j["levels"][4]["box"][8]; w = float.fromhex(b[1]) - float.fromhex(b[0]); j["levels"][4]["box"][8] = [add(b[0], 4 * w), add(b[1], 4 * w)]'
# phi_5's enclosure moved past the checker's own (the upper end below the true phi_5)
tamper ncas5_phi_moved       "$T/ncas5.json" 1 'p = j["levels"][4]["phi"]; w = float.fromhex(p[1]) - float.fromhex(p[0]); j["levels"][4]["phi"] = [add(p[0], -w), add(p[0], -w / 2)]'
echo "nonlinear2: 8 certificates confirmed, $n_rej tampered copies rejected"
