#!/usr/bin/env bash
# fog-check end to end: certificates made at test time by the prove-* executables (small, fast
# settings; plus the committed proofs/data/cascade_certificate_k6.json) must be CONFIRMED, and
# every tampered copy must be rejected: exit 1 with a "not confirmed:" line (or exit 2 for the
# malformed ones). Usage: bash tamper.sh <bin-dir> <source-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: tamper.sh <bin-dir> <source-dir>}
SRC=${2:?usage: tamper.sh <bin-dir> <source-dir>}
. "$(dirname "$0")/tamper_lib.sh"   # T, fail, CHECK, gen (its tamper is redefined below: no expected exit)

# ---- certificates from the provers
gen step    "$BIN/prove-step" --w -0.42 --certificate "$T/step.json"
gen stepbox "$BIN/prove-step" --w -0.42 --w-hi -0.4199 --certificate "$T/stepbox.json"
gen stepmp  "$BIN/prove-step" --w -0.42 --precision 128 --certificate "$T/stepmp.json"
gen freeze  "$BIN/prove-step" --w -0.1 --certificate "$T/freeze.json"
gen stepbx  "$BIN/prove-step" --w -0.42 --tau-l 5 --tau-l-hi 5.001 --certificate "$T/steppar.json"
# a mass box m in [60, 80] (the certified-regions figure's mass row) and its corner m = 60, w = -0.41
gen stepm   "$BIN/prove-step" --w -0.42 --w-hi -0.41 --m 60 --m-hi 80 --certificate "$T/stepm.json"
gen stepmc  "$BIN/prove-step" --w -0.41 --m 60 --certificate "$T/stepmc.json"
# a w box straddling the freezing boundary: prove-step proves nothing (not_verified, exit 1)
"$BIN/prove-step" --w -0.373 --w-hi -0.372 --phi -2 --certificate "$T/stepnv.json" > "$T/stepnv.log" 2>&1
grep -q '"verdict": "not_verified"' "$T/stepnv.json" || fail "prove-step --w -0.373 --w-hi -0.372 --phi -2 is no longer not_verified"
gen p3      "$BIN/prove-periodic-orbit" --period 3 --certificate "$T/p3.json"
gen p2      "$BIN/prove-periodic-orbit" --period 2 --phi -1.035 --certificate "$T/p2.json"
gen hs      "$BIN/prove-horseshoe" --certificate "$T/hs.json"
gen default "$BIN/prove-default" --out "$T/default"
gen c3      "$BIN/prove-cascade" --guess "$SRC/proofs/data/cascade_guess.json" --levels 3 --no-chaos --out "$T/c3.json" --quiet
gen regions "$BIN/prove-regions" --plane phi --quick --threads 1 --out "$T/regions_phi.csv" --checkpoint none --quiet
gen regtau  "$BIN/prove-regions" --plane tau --coarse 4x4 --max-depth 1 --threads 1 --out "$T/regions_tau.csv" --checkpoint none --quiet
# four entropy rows (2-horseshoes of f^2) inside the chaotic band near phi = -1.98 of the default phi axis
gen regent  "$BIN/prove-regions" --plane phi --phi-lo -1.9811 --phi-hi -1.9796 --coarse 4 --max-depth 1 --chaos-depth 1 --threads 1 --out "$T/regions_entropy.csv" --checkpoint none --quiet
# a fast-walking box (tau_r = 55: the fast period-1 orbit lies below the window)
gen regfast "$BIN/prove-regions" --plane tau --tau-l-lo 5 --tau-l-hi 5.01 --tau-r-lo 55 --tau-r-hi 55.01 --coarse 1x1 --max-depth 0 --p3-depth 0 --threads 1 --out "$T/regions_fast.csv" --checkpoint none --quiet
# six window_freezes rows (every speed of the window freezes within ~20 steps) near phi = -2 pi
gen regwin  "$BIN/prove-regions" --plane phi --phi-lo -6.2 --phi-hi -5.9 --coarse 6 --max-depth 0 --window-classes --chaos-depth 0 --threads 1 --out "$T/regions_window.csv" --checkpoint none --quiet
cp "$SRC/proofs/data/cascade_certificate_k6.json" "$T/k6.json"

n_ok=0
accept() {
  "$CHECK" "$1" > "$T/acc.log" 2>&1 || { cat "$T/acc.log"; fail "untampered $1 not confirmed"; }
  grep -q "^CONFIRMED:" "$T/acc.log" || fail "no CONFIRMED line for $1"
  if grep -q "^not confirmed" "$T/acc.log"; then fail "not-confirmed line in an accepted run ($1)"; fi
  n_ok=$((n_ok + 1))
}
# stepmp: prove-step --precision 128 states exactly the MPFI w box it proved (width ~1e-38); fog-check
# works at >= 128 + 64 bits for it. (Before the prover recorded that box it stated the binary64 hull,
# over which its enclosures were too narrow, and fog-check rejected it.)
for f in step stepbox freeze steppar stepmp stepm stepnv p3 p2 hs c3 k6; do accept "$T/$f.json"; done
accept "$T/default/periodic-orbit-p3.json"
accept "$T/default/horseshoe.json"
accept "$T/regions_phi.csv"
accept "$T/regions_tau.csv"
accept "$T/regions_entropy.csv"
n_ent=$(grep -c "^confirmed: region entropy" "$T/acc.log")
[ "$n_ent" -eq 4 ] || { cat "$T/acc.log"; fail "expected 4 confirmed entropy rows, got $n_ent"; }
accept "$T/regions_window.csv"
n_win=$(grep -c "^confirmed: region window_freezes" "$T/acc.log")
[ "$n_win" -eq 6 ] || { cat "$T/acc.log"; fail "expected 6 confirmed window_freezes rows, got $n_win"; }
# no_survivor (every speed of W freezes or leaves W within window_steps) is not written where the
# fast orbit is proven (fast_walking comes first); stated instead of the fast-walking facts of that box
# it is true (the images leave W below, towards the fast orbit, or freeze) and must be confirmed: the
# outside of W is the leave seed of the checker's window tiling
python3 - "$T/regions_fast.csv" "$T/regions_nosurv.csv" <<'PY' || fail "no_survivor csv"
import sys
lines = open(sys.argv[1]).read().split("\n")
C = next(l for l in lines if l.startswith("cell,")).split(",")
for k, l in enumerate(lines):
    if l and l[0].isdigit():
        f = l.split(",")
        assert f[C.index("class")] == "fast_walking", l
        for n, v in (("class", "no_survivor"), ("window_steps", "60"), ("attr_period", "0"), ("multiplier_lo", ""),
                     ("multiplier_hi", ""), ("orbit", ""), ("band", "")):
            f[C.index(n)] = v
        lines[k] = ",".join(f)
open(sys.argv[2], "w").write("\n".join(lines))
PY
accept "$T/regions_nosurv.csv"
grep -q "^confirmed: region no_survivor" "$T/acc.log" || { cat "$T/acc.log"; fail "the no_survivor row is not confirmed"; }

# ---- tamperings: python edits the JSON object j; fog-check must reject (exit 1) ----
n_rej=0
tamper() {  # name source python-code
  local name=$1 src=$2 code=$3 ext=${2##*.}
  python3 - "$src" "$T/t_$name.$ext" "$code" <<'PY' || fail "tamper script $name"
import json, sys, math
src, dst, code = sys.argv[1], sys.argv[2], sys.argv[3]
def ulp_up(h):   return float.hex(math.nextafter(float.fromhex(h), math.inf))
def ulp_down(h): return float.hex(math.nextafter(float.fromhex(h), -math.inf))
def add(h, d):   return float.hex(float.fromhex(h) + d)
if src.endswith(".csv"):
    lines = open(src).read().split("\n")
    exec(code)
    open(dst, "w").write("\n".join(lines))
else:
    j = json.load(open(src))
    exec(code)
    json.dump(j, open(dst, "w"), indent=1)
PY
  "$CHECK" "$T/t_$name.$ext" > "$T/t_$name.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { cat "$T/t_$name.log"; fail "tampered '$name' not rejected (exit $rc, expected 1)"; }
  grep -q "^not confirmed: " "$T/t_$name.log" || { cat "$T/t_$name.log"; fail "no 'not confirmed:' line for '$name'"; }
  n_rej=$((n_rej + 1))
  echo "rejected: $name: $(grep -m1 '^not confirmed: ' "$T/t_$name.log" | cut -c1-160)"
}
# step
tamper step_w_enclosure_ulp   "$T/step.json"    'j["w_enclosure"][0] = ulp_up(j["w_enclosure"][0])   # the exact -0.42 falls outside'
tamper step_T_shift           "$T/step.json"    'e = j["enclosures"]["T"]; j["enclosures"]["T"] = [add(e[1], 1e-15), add(e[1], 2e-15)]'
tamper step_f_point           "$T/step.json"    'e = j["enclosures"]["f"]; j["enclosures"]["f"] = [e[0], e[0]]'
tamper step_df_narrow         "$T/step.json"    'e = j["enclosures"]["df_dw"]; j["enclosures"]["df_dw"] = [e[1], e[1]]'
tamper step_dT_wrong          "$T/step.json"    'j["enclosures"]["dT_dw"] = ["0x1p+0", "0x1p+1"]'
tamper step_param_tau_r       "$T/step.json"    'j["inputs"]["params"]["tau_r"] = "35.01"'
tamper step_param_g           "$T/step.json"    'j["inputs"]["params"]["g"] = "9.81"'
tamper step_verdict_freezes   "$T/step.json"    'j["verdict"] = "freezes"; j["enclosures"] = {"t_freeze_window": ["0x1p-4", "0x1p-3"]}'
tamper step_w_changed         "$T/step.json"    'j["inputs"]["w"] = "-0.43"'
tamper step_w_into_freeze     "$T/step.json"    'j["w_enclosure"] = ["-0x1.ae147ae147ae2p-2", "-0x1.999999999999ap-4"]; j["inputs"]["w_hi"] = "-0.1"'
# the mass box: f's upper end one ulp below the proven f(-0.41) at m = 60 (a point of the box)
tamper stepm_f_past_corner    "$T/stepm.json"   'c = json.load(open(src.replace("stepm.json", "stepmc.json")))["enclosures"]["f"][0]; j["enclosures"]["f"][1] = ulp_down(c)'
# not_verified: no claim, so none may be stated
tamper stepnv_enclosure       "$T/stepnv.json"  'j["enclosures"] = {"f": ["-0x1p-1", "-0x1p-2"]}'
tamper stepnv_check_proven    "$T/stepnv.json"  'j["checks"]["first_crossing"] = "proven"'
tamper stepnv_unknown_status  "$T/stepnv.json"  'j["verdict"] = "probably_verified"'
tamper stepbox_w_hi_outside   "$T/stepbox.json" 'j["inputs"]["w_hi"] = "-0.41"'
tamper steppar_box_widened    "$T/steppar.json" 'j["inputs"]["params"]["tau_l_hi"] = "5.5"'
tamper step_checks_freeze     "$T/step.json"    'j.setdefault("checks", {})["freeze"] = "proven"'
# freeze
tamper freeze_w_into_walking  "$T/freeze.json"  'j["w_enclosure"] = ["-0x1.ae147ae147ae2p-2", "-0x1.9999999999999p-4"]'
tamper freeze_window_moved    "$T/freeze.json"  'j["enclosures"]["t_freeze_window"] = ["0x1.8p-3", "0x1p-2"]'
tamper freeze_window_narrowed "$T/freeze.json"  'w = j["enclosures"]["t_freeze_window"]; j["enclosures"]["t_freeze_window"] = [w[0], add(w[0], 1e-3)]'
tamper freeze_verdict_step    "$T/freeze.json"  'j["verdict"] = "verified"; j["enclosures"] = {"T": ["0x1p-1", "0x1p+0"], "f": ["-0x1p-1", "-0x1p-2"], "df_dw": ["0x1p+0", "0x1p+1"], "dT_dw": ["0x1p+0", "0x1p+3"]}'
# periodic orbit
tamper p3_multiplier_narrow   "$T/p3.json"      'm = j["results"]["multiplier"]; j["results"]["multiplier"] = [m[0], m[0]]'
tamper p3_wrong_period        "$T/p3.json"      'j["claims"]["period"] = 2'
tamper p3_wrong_min_period    "$T/p3.json"      'j["claims"]["minimal_period"] = 1'
tamper p3_stability           "$T/p3.json"      'j["claims"]["stability"] = "repelling"'
tamper p3_E1_shift            "$T/p3.json"      'b = j["boxes"]["enclosure"][0]; j["boxes"]["enclosure"][0] = [add(b[0], 1e-11), add(b[1], 1e-11)]'
tamper p3_U2_shift            "$T/p3.json"      'b = j["boxes"]["uniqueness"][1]; j["boxes"]["uniqueness"][1] = [add(b[0], 1e-6), add(b[1], 1e-6)]'
tamper p3_param_phi           "$T/p3.json"      'j["inputs"]["params"]["phi"] = "-1.5707"'
tamper p3_extra_check         "$T/p3.json"      '(j["checks"] if "checks" in j else j["verdicts"])["entropy_bound"] = "proven"'
tamper p2_E_swapped_period    "$T/p2.json"      'j["boxes"]["enclosure"] = [j["boxes"]["enclosure"][0]] * 2; j["boxes"]["uniqueness"] = [j["boxes"]["uniqueness"][0]] * 2'
# covering
tamper hs_entropy_changed     "$T/hs.json"      'j["claims"]["log_entropy_lower"] = add(j["claims"]["log_entropy_lower"], 1e-3)'
tamper hs_entropy_ulp         "$T/hs.json"      'j["claims"]["log_entropy_lower"] = ulp_up(ulp_up(j["claims"]["log_entropy_lower"]))'
tamper hs_dropped_covering    "$T/hs.json"      'j["claims"]["edges"] = [[0, 1], [1, 0]]'
tamper hs_false_covering      "$T/hs.json"      'j["claims"]["edges"] = [[1, 1], [1, 1]]'
tamper hs_interval_moved      "$T/hs.json"      'i = j["intervals"][1]; j["intervals"][1] = [i[0], add(i[1], 1e-3)]'
tamper hs_orbit_count         "$T/hs.json"      'j["claims"]["periods"][-1]["orbit_count_lower_bound"] = "26"'
tamper hs_loop_not_primitive  "$T/hs.json"      'j["claims"]["periods"][3]["loop"] = [1, 2, 1, 2]'
tamper hs_param_tau_l         "$T/hs.json"      'j["inputs"]["params"]["tau_l"] = "5.1"'
tamper hs_spectral_c          "$T/hs.json"      'j["claims"]["spectral"]["c_num"] = str(int(j["claims"]["spectral"]["c_num"]) + 10**6)'
tamper hs_f_lo_shift          "$T/hs.json"      'e = j["results"]["interval_info"][0]["f_lo"]; j["results"]["interval_info"][0]["f_lo"] = [e[1], e[1]]'
# cascade (committed k6 certificate: levels, windows, deltas, chaos)
tamper k6_level_phi_narrow    "$T/k6.json"      'p = j["levels"][2]["phi"]; j["levels"][2]["phi"] = [p[0], p[0]]'
tamper k6_level_box_shift     "$T/k6.json"      'b = j["levels"][1]["box"][0]; j["levels"][1]["box"][0] = [add(b[0], 1e-9), add(b[1], 1e-9)]'
tamper k6_slope               "$T/k6.json"      's = j["levels"][3]["slope"]; j["levels"][3]["slope"] = [s[1], s[1]]'
tamper k6_window_multiplier   "$T/k6.json"      'm = j["windows"][2]["multiplier"]; j["windows"][2]["multiplier"] = [m[0], m[0]]'
tamper k6_window_phase        "$T/k6.json"      'j["windows"][1]["phi"] = "-0.7"'
tamper k6_window_period       "$T/k6.json"      'j["windows"][3]["period"] = 4'
tamper k6_delta               "$T/k6.json"      'd = j["deltas"][1]["delta"]; j["deltas"][1]["delta"] = [d[0], d[0]]'
tamper k6_chaos_entropy_ulp   "$T/k6.json"      'c = j["chaos"][0]; c["entropy_lower_bound"] = ulp_up(c["entropy_lower_bound"])'
tamper k6_chaos_phase         "$T/k6.json"      'j["chaos"][3]["phi"] = "-1.2"'
tamper k6_chaos_n             "$T/k6.json"      'j["chaos"][3]["n"] = 2; j["chaos"][3]["entropy_lower_bound"] = "0x1.62e42fefa39efp-2"'
tamper k6_param_tau_r         "$T/k6.json"      'j["inputs"]["params"]["tau_r"] = "35.1"'
tamper k6_false_region        "$T/k6.json"      'j["regions"] = [{"phi_lo": "-1.37", "phi_hi": "-1.369", "candidate": "orbit", "status": "attracting period-6 orbit"}]'
tamper k6_all_proven          "$T/k6.json"      'j["all_proven"] = False'
tamper k6_level_min_period    "$T/k6.json"      'j["levels"][4]["minimal_period"] = False'
# cascade (fresh, with the flip normal form)
tamper c3_flip_subcritical    "$T/c3.json"      'j["levels"][0]["normal_form"]["supercritical"] = False'
tamper c3_normal_form_c       "$T/c3.json"      'c = j["levels"][1]["normal_form"]["c"]; j["levels"][1]["normal_form"]["c"] = [c[1], c[1]]'
tamper c3_normal_form_g1      "$T/c3.json"      'j["levels"][2]["normal_form"]["g1"] = ["-0x1.8p+0", "-0x1.4p+0"]'
tamper c3_checks_chaos        "$T/c3.json"      'j.setdefault("checks", {})["chaos"] = "proven"'
# regions CSV (columns by name): relabel a proven box, move its orbit or band, narrow its
# multiplier, claim a fact for an undecided box
REG='
C = next(l for l in lines if l.startswith("cell,")).split(",")
def row(cls):
    return next(k for k, l in enumerate(lines) if l and l[0].isdigit() and l.split(",")[C.index("class")] == cls)
def setf(i, name, v):
    f = lines[i].split(","); f[C.index(name)] = v; lines[i] = ",".join(f)
def getf(i, name): return lines[i].split(",")[C.index(name)]
def shift_pairs(t, d):  # each pair moved by d times its own width (off the true orbit/band)
    out = []
    for p in t.split(";"):
        lo, hi = p.split(":"); w = float.fromhex(hi) - float.fromhex(lo)
        out.append(add(lo, d * w) + ":" + add(hi, d * w))
    return ";".join(out)
'
tamper regions_relabel        "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "class", "attracting_p1")'
tamper regions_relabel_window "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "class", "window_freezes"); setf(i, "window_steps", "3")'
tamper regions_orbit_moved    "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "orbit", shift_pairs(getf(i, "orbit"), 1.5))'
tamper regions_band_moved     "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "band", shift_pairs(getf(i, "band"), 0.7))'
tamper regions_band_cut       "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); lo, hi = getf(i, "orbit").split(";")[0].split(":")
setf(i, "band", float.hex(0.5 * float.fromhex(lo) + 0.5 * float.fromhex(hi)) + ":" + getf(i, "band").split(";")[0].split(":")[1])'
tamper regions_multiplier     "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "multiplier_hi", getf(i, "multiplier_lo"))'
tamper regions_false_attract  "$T/regions_phi.csv" "$REG"'
i = row("undecided"); j = row("fast_walking")
for n in ("class", "attr_period", "multiplier_lo", "multiplier_hi", "orbit", "band"): setf(i, n, getf(j, n))'
tamper regions_false_w0       "$T/regions_phi.csv" "$REG"'
i = row("fast_walking"); setf(i, "w0_freezes", "1"); setf(i, "w0_freeze_steps", "3")'
tamper regions_w0_steps       "$T/regions_tau.csv" "$REG"'
i = next(k for k, l in enumerate(lines) if l and l[0].isdigit() and getf(k, "w0_freezes") == "1")
setf(i, "w0_freeze_steps", str(int(getf(i, "w0_freeze_steps")) + 3))'
# window rows: fewer steps than needed, the lemma's freeze point moved into the walking speeds, the
# row's phi box moved onto the attracting range (a fixed point walks in the window there)
tamper regions_window_steps   "$T/regions_window.csv" "$REG"'
i = row("window_freezes"); setf(i, "window_steps", "3")'
tamper regions_window_wf      "$T/regions_window.csv" "$REG"'
i = row("window_freezes"); setf(i, "freeze_from_hex", float.hex(-0.45))'
tamper regions_window_box     "$T/regions_window.csv" "$REG"'
i = row("window_freezes"); setf(i, "phi_lo_hex", float.hex(-4.8)); setf(i, "phi_hi_hex", float.hex(-4.79)); setf(i, "phi_lo", "-4.8"); setf(i, "phi_hi", "-4.79")
setf(i, "freeze_from_hex", "")   # without the lemma seed: the tiling itself must fail'
tamper regions_nosurv_steps   "$T/regions_nosurv.csv" "$REG"'
i = row("no_survivor"); setf(i, "window_steps", "1")   # w = -0.45 steps to -0.514, still in W'
tamper regions_decimal_box    "$T/regions_window.csv" "$REG"'
i = row("window_freezes"); setf(i, "phi_lo", "-4.8"); setf(i, "phi_hi", "-4.79")   # the display ends disagree with the exact ones'
# entropy rows: the horseshoe field "n;low|high;u1;u2m;u2p;u3" and the bound log(2)/n
HS="$REG"'
i = row("entropy"); h = getf(i, "horseshoe").split(";")
def seth(k, v): h[k] = v; setf(i, "horseshoe", ";".join(h))
'
tamper regions_hs_u1_moved    "$T/regions_entropy.csv" "$HS"'
seth(2, add(h[2], -0.03))          # u1 below f^2(u2m): the covering [u2m] -> below u1 fails'
tamper regions_hs_u3_moved    "$T/regions_entropy.csv" "$HS"'
seth(5, add(h[5], 0.03))           # u3 into the freezing speeds: f^2 is not defined on [u2p, u3]'
tamper regions_entropy_n1     "$T/regions_entropy.csv" "$HS"'
setf(i, "entropy_n", "1"); seth(0, "1"); setf(i, "entropy_lower", float.hex(math.log(2) * (1 - 1e-15)))  # f itself is no horseshoe there'
tamper regions_entropy_n3     "$T/regions_entropy.csv" "$HS"'
setf(i, "entropy_n", "3")          # disagrees with the horseshoe field n = 2'
tamper regions_entropy_ulp    "$T/regions_entropy.csv" "$HS"'
setf(i, "entropy_lower", ulp_up(getf(i, "entropy_lower")))  # one ulp above log(2)/2'
tamper regions_false_entropy  "$T/regions_phi.csv" "$REG"'
i = row("undecided")
for n, v in (("class", "entropy"), ("entropy_n", "2"), ("entropy_lower", "0x1.62e42fefa39efp-2"),
             ("horseshoe", "2;high;-0x1.a7ab93ee82919p-2;-0x1.97b5e034814cep-2;-0x1.9790646d83a33p-2;-0x1.89a7759561a6cp-2")): setf(i, n, v)'

# ---- malformed input: exit 2, naming the field ----
malformed() {  # name file-content expected-text
  printf '%s' "$2" > "$T/m_$1.json"
  "$CHECK" "$T/m_$1.json" > "$T/m_$1.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || { cat "$T/m_$1.log"; fail "malformed '$1': exit $rc, expected 2"; }
  grep -q "$3" "$T/m_$1.log" || { cat "$T/m_$1.log"; fail "malformed '$1': message does not name '$3'"; }
}
malformed not_json '{"schema_version": 1,' "invalid JSON"
malformed no_kind '{"schema_version": 1}' "kind"
malformed bad_schema '{"schema_version": 7, "kind": "step"}' "schema_version"
malformed bad_hex "$(python3 -c "
import json; j=json.load(open('$T/p3.json')); j['boxes']['enclosure'][0][0]='-0x1.zzp-2'; print(json.dumps(j))")" "boxes.enclosure"
malformed bad_param "$(python3 -c "
import json; j=json.load(open('$T/p3.json')); j['inputs']['params']['tau_l']='five'; print(json.dumps(j))")" "tau_l"
"$CHECK" "$T/does-not-exist.json" > /dev/null 2>&1; [ $? -eq 2 ] || fail "missing file: expected exit 2"

echo "fog-check: $n_ok untampered certificates confirmed, $n_rej tamperings rejected, malformed input exit 2"
[ $n_rej -ge 30 ] || fail "only $n_rej tamperings"
