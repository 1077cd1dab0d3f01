#!/usr/bin/env bash
# fog-check on NONLINEAR certificates (inputs.model = "ip-nonlinear", Eq. 10 with sin(theta)):
# the period-3 orbit of prove-periodic-orbit and the horseshoe of prove-horseshoe, made at test time,
# must be CONFIRMED by fog-check's own validated integrator (checker/src/nonlinear.cpp); tampered
# copies must be rejected (exit 1 with a "not confirmed:" line; exit 2 for a malformed model name).
# Usage: bash nonlinear.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: nonlinear.sh <bin-dir>}
. "$(dirname "$0")/tamper_lib.sh"   # T, fail, CHECK, gen, tamper
gen np3 "$BIN/prove-periodic-orbit" --period 3 --model ip-nonlinear --certificate "$T/np3.json"
# the horseshoe intervals of the default nonlinear search (given, to skip the search)
gen nhs "$BIN/prove-horseshoe" --model ip-nonlinear \
  --intervals=-0x1.b4aa5ac3f82b2p-2:-0x1.9ecc37927179ep-2,-0x1.9ecc37927179ep-2:-0x1.8977ff38f51fep-2 \
  --certificate "$T/nhs.json"
# a small-angle step certificate, for the model switch (its enclosures are refuted by the nonlinear step)
gen step "$BIN/prove-step" --w -0.42 --certificate "$T/step.json"

for f in np3 nhs; do
  grep -q '"model": "ip-nonlinear"' "$T/$f.json" || fail "$f.json is not a nonlinear certificate"
  "$CHECK" "$T/$f.json" > "$T/acc.log" 2>&1 || { cat "$T/acc.log"; fail "untampered $f.json not confirmed"; }
  grep -q "^CONFIRMED:" "$T/acc.log" || fail "no CONFIRMED line for $f.json"
  if grep -q "^not confirmed" "$T/acc.log"; then fail "not-confirmed line in an accepted run ($f.json)"; fi
  echo "confirmed: $f.json"
done

# the orbit: E_1's lower end moved inward to 2 ulps above the double nearest x_1 (the prover's
# refined guess): the true orbit point falls outside E_1
tamper np3_E1_end_inward   "$T/np3.json" 1 'b = j["boxes"]["enclosure"][0]; b[0] = ulp_up(ulp_up(j["inputs"]["guess"][0]))'
tamper np3_multiplier_narrow "$T/np3.json" 1 'm = j["results"]["multiplier"]; j["results"]["multiplier"] = [m[0], m[0]]'
tamper np3_multiplier_ulp  "$T/np3.json" 1 'm = j["results"]["multiplier"]; j["results"]["multiplier"] = [ulp_up(m[0]), ulp_up(m[0])]'
tamper np3_model_ip        "$T/np3.json" 1 'j["inputs"]["model"] = "ip"   # the small-angle orbit is elsewhere'
tamper np3_model_dropped   "$T/np3.json" 1 'del j["inputs"]["model"]       # absent = small-angle model'
tamper np3_stability       "$T/np3.json" 1 'j["claims"]["stability"] = "repelling"'
tamper np3_param_tau_r     "$T/np3.json" 1 'j["inputs"]["params"]["tau_r"] = "35.01"'
tamper np3_model_unknown   "$T/np3.json" 2 'j["inputs"]["model"] = "ip-nonlinar"' inputs.model
tamper nhs_entropy_changed "$T/nhs.json" 1 'j["claims"]["log_entropy_lower"] = add(j["claims"]["log_entropy_lower"], 1e-3)'
tamper nhs_entropy_ulp     "$T/nhs.json" 1 'j["claims"]["log_entropy_lower"] = ulp_up(ulp_up(j["claims"]["log_entropy_lower"]))'
tamper nhs_model_ip        "$T/nhs.json" 1 'j["inputs"]["model"] = "ip"'
tamper nhs_f_lo_point      "$T/nhs.json" 1 'e = j["results"]["interval_info"][0]["f_lo"]; j["results"]["interval_info"][0]["f_lo"] = [e[1], e[1]]'
tamper nhs_false_covering  "$T/nhs.json" 1 'j["claims"]["edges"] = [[1, 1], [1, 1]]'
tamper step_model_nonlinear "$T/step.json" 1 'j["inputs"]["model"] = "ip-nonlinear"   # the small-angle enclosures do not hold for Eq. 10'
echo "nonlinear: 2 certificates confirmed, $n_rej tampered copies rejected"
