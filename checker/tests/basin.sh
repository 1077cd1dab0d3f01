#!/usr/bin/env bash
# fog-check on basin_boundary certificates (prove-interventions), made at test time:
#   * the basin theorem at the defaults (boundary w*, fast orbit, expansion on U, band J, fast side,
#     slow side, w_hi freezes) and step-length = -0.0545 (one exact value, no slow walking with a
#     boundary, witness at -0.0552) are CONFIRMED;
#   * push-off tau_r in [46.1, 46.105] (past the fold: no boundary, "every speed freezes or enters J",
#     with the witness at tau_r = 46 and its own boundary) is CONFIRMED;
#   * step-length theta_reset in [-0.0545, -0.05448] (2 boxes; the checker's mean-value form along
#     theta_reset, step_jet direction 4, with theta_h = -2 theta_reset) is CONFIRMED;
#   * tampered copies are rejected (exit 1 with a "not confirmed:" line).
# Usage: bash basin.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: basin.sh <bin-dir>}
. "$(dirname "$0")/tamper_lib.sh"   # T, fail, CHECK, gen, tamper
PI="$BIN/prove-interventions"
gen basin   "$PI" --certificate "$T/basin.json"
gen pushoff "$PI" --intervention push-off --box-lo 46.1 --box-hi 46.105 --pieces 1 --witness 46 --certificate "$T/pushoff.json"
# a box whose first tiling counts more steps than the prover states (55 against 51): confirmed only
# through the critical-chain refinement of the count (fate.cpp), which the debug trace shows
gen pushoff6 "$PI" --intervention push-off --box-lo 46.125 --box-hi 46.13 --pieces 1 --witness 46 --certificate "$T/pushoff6.json"
gen steplen "$PI" --intervention step-length --box-lo -0.0545 --box-hi -0.0545 --witness -0.0552 --certificate "$T/steplen.json"
gen steplenbox "$PI" --intervention step-length --box-lo -0.0545 --box-hi -0.05448 --pieces 2 --witness -0.0552 --certificate "$T/steplenbox.json"

for f in basin steplen steplenbox pushoff pushoff6; do
  "$CHECK" "$T/$f.json" > "$T/acc_$f.log" 2>&1 || { cat "$T/acc_$f.log"; fail "untampered $f.json not confirmed"; }
  grep -q "^CONFIRMED:" "$T/acc_$f.log" || fail "no CONFIRMED line for $f.json"
  if grep -q "^not confirmed" "$T/acc_$f.log"; then fail "not-confirmed line in an accepted run ($f.json)"; fi
  echo "confirmed: $f.json"
done
for c in boundary fast_orbit expansion band w_hi_freezes fast_side slow_side verdict; do
  grep -q "^confirmed: $c: " "$T/acc_basin.log" || fail "basin.json: $c not confirmed"
done
for c in boundary expansion band slow_side no_slow_walking witness verdict; do
  grep -q "^confirmed: $c: " "$T/acc_steplen.log" || fail "steplen.json: $c not confirmed"
done
for c in inputs.box boundary fast_orbit expansion band slow_side no_slow_walking witness verdict; do
  grep -q "^confirmed: $c: " "$T/acc_steplenbox.log" || fail "steplenbox.json: $c not confirmed"
done

for c in inputs.box fast_orbit band w_hi_freezes no_slow_walking witness verdict; do
  grep -q "^confirmed: $c: " "$T/acc_pushoff.log" || fail "pushoff.json: $c not confirmed"
done

FOGCHECK_DEBUG=1 "$CHECK" "$T/pushoff6.json" > /dev/null 2> "$T/dbg_pushoff6.log" || fail "pushoff6.json not confirmed with the debug trace"
grep -q "window_fate refinement 1:" "$T/dbg_pushoff6.log" || fail "pushoff6.json: the step count was not refined"
stated=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["results"][0]["no_slow_walking"]["max_steps"])' "$T/pushoff6.json")
first=$(sed -n 's/.*fate_within: start tiling 64 over the gaps: \([0-9]*\) steps.*/\1/p' "$T/dbg_pushoff6.log" | head -1)
[ -n "$first" ] && [ "$first" -le "$stated" ] || fail "pushoff6.json: the refined first tiling counts ${first:-?} steps, over the stated $stated"
echo "pushoff6.json: the first tiling, refined, counts $first steps (stated $stated)"

# past the fold no box has a basin boundary: a side claim stated proven there is vacuous, not confirmed
tamper pushoff_slow_side_vacuous "$T/pushoff.json" 1 'j["checks"]["slow_side"] = "proven"'
# a result claiming a wider range of speeds than the inputs the checks cover
tamper w_range_widened "$T/basin.json" 1 'j["results"][0]["w_range"][0] = "-0x1.8p+2"'
# the witness's stated window moved off the orbit
tamper witness_window_moved "$T/steplen.json" 1 'j["witness"]["window"] = ["-0x1p-1", "-0x1.8p-2"]'

B='r = j["results"][0]'
tamper boundary_enclosure_past "$T/basin.json" 1 "$B"'; e = r["boundary"]["enclosure"][0]; r["boundary"]["enclosure"][0] = [ulp_up(e[1]), ulp_up(ulp_up(e[1]))]   # one ulp past the enclosure: excludes w*'
tamper boundary_multiplier_point "$T/basin.json" 1 "$B"'; m = r["boundary"]["multiplier"]; r["boundary"]["multiplier"] = [m[0], m[0]]'
tamper fast_multiplier_point   "$T/basin.json" 1 "$B"'; m = r["fast_orbit"]["multiplier"]; r["fast_orbit"]["multiplier"] = [m[1], m[1]]'
tamper expansion_U_widened     "$T/basin.json" 1 "$B"'; x = r["expansion"]; x["U"][0] = float.hex(-1.2); x["f"] = [float.hex(-10.0), float.hex(10.0)]; x["df_dw"] = [float.hex(-10.0), float.hex(10.0)]   # f < 1 near the fast orbit'
tamper expansion_df_narrowed   "$T/basin.json" 1 "$B"'; d = r["expansion"]["df_dw"]; r["expansion"]["df_dw"] = [float.hex(1.6), d[1]]   # excludes the slope 1.527 at w*'
tamper band_J_hi_moved         "$T/basin.json" 1 "$B"'; J = r["band"]["J"][0]; J[1] = add(r["band"]["image"][0][1], -0.05)   # f(J) is no longer inside J'
tamper fast_fate_window_gap    "$T/basin.json" 1 "$B"'; w = r["fast_fate"]["window"]; w[1] = add(w[1], -0.01)   # a gap below U'
tamper fast_fate_window_lo     "$T/basin.json" 1 "$B"'; w = r["fast_fate"]["window"]; w[0] = float.hex(-2.9)   # w_lo = -3 not covered'
tamper slow_fate_window_gap    "$T/basin.json" 1 "$B"'; w = r["slow_fate"]["window"]; w[0] = add(w[0], 0.01)'
tamper no_slow_walking_false   "$T/basin.json" 1 "$B"'; r["checks"]["no_slow_walking"] = "proven"; r["no_slow_walking"] = {"form": "every speed slower than w* freezes", "window": r["slow_fate"]["window"], "max_steps": 1000, "pieces": 1, "froze": 1, "left_high": 0}; j["checks"]["no_slow_walking"] = "proven"   # slow walking exists at the defaults'
tamper tau_r_36                "$T/basin.json" 1 'j["inputs"]["params"]["tau_r"] = "36"'
tamper unknown_check           "$T/basin.json" 1 'j["checks"]["chaos"] = "proven"'
# a step bound below the truth: the double orbit from w0 = -0.38846 at tau_r = 46.1 (fog orbit) first
# enters J (w <= J.hi) after 44 steps, so "within 40 steps" is false
tamper pushoff_steps_too_few   "$T/pushoff.json" 1 'j["results"][0]["no_slow_walking"]["max_steps"] = 40'
tamper param_box_widened       "$T/pushoff.json" 1 'p = j["results"][0]["param_box"]["tau_r"]; p[1] = add(p[1], 0.1)'
tamper witness_repelling       "$T/steplen.json" 1 'j["witness"]["stability"] = "repelling"'
tamper witness_value           "$T/steplen.json" 1 'j["witness"]["value"] = "-0.0545"   # no slow orbit there'
tamper witness_period          "$T/steplen.json" 1 'j["witness"]["period"] = 2; j["witness"]["enclosure"] *= 2; j["witness"]["uniqueness"] *= 2'
tamper exact_value_changed     "$T/steplen.json" 1 'j["inputs"]["params"]["theta_reset"] = "-0.0546"'
tamper steplen_nsw_window      "$T/steplen.json" 1 "$B"'; w = r["no_slow_walking"]["window"]; w[0] = add(w[0], 0.01)   # a gap above U'
# over a theta_reset box w* moves (about 3e-5 over the 1e-5 box): its enclosure shrunk to 1e-9 around
# the stated midpoint cannot hold w* for every theta_reset of the box; likewise the fast orbit's
# multiplier reduced to one end point
tamper steplenbox_boundary_point "$T/steplenbox.json" 1 "$B"'; e = r["boundary"]["enclosure"][0]; m = 0.5 * (float.fromhex(e[0]) + float.fromhex(e[1])); r["boundary"]["enclosure"][0] = [float.hex(m - 1e-9), float.hex(m + 1e-9)]'
tamper steplenbox_fast_multiplier "$T/steplenbox.json" 1 "$B"'; m = r["fast_orbit"]["multiplier"]; r["fast_orbit"]["multiplier"] = [m[0], m[0]]'
tamper missing_field           "$T/basin.json" 2 "$B"'; del r["boundary"]["uniqueness"]' "boundary.uniqueness"
echo "basin: $n_rej tampered or malformed copies rejected"
[ "$n_rej" -ge 8 ] || fail "too few tamperings"
echo "PASS"
