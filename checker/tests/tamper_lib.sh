# Sourced at the top of the fog-check script tests (basin.sh, nonlinear.sh, nonlinear2.sh, tamper.sh) after
# BIN (the build's bin directory) is set. Sets up T (a scratch directory, removed at exit unless
# KEEP_T is set), fail, CHECK (the fog-check binary) and
#
#   gen NAME PROVER ARGS...    runs a prover, its output in $T/NAME.log; fails the test if it does not prove
#   tamper NAME SOURCE EXPECTED-EXIT PYTHON-CODE [TEXT]
#
# tamper writes $T/t_NAME.json: SOURCE's JSON as j, changed by PYTHON-CODE (helpers ulp_up, ulp_down,
# add on hex-float strings), runs fog-check on it and requires EXPECTED-EXIT: 1 with a "not
# confirmed:" line, or 2 (malformed) with TEXT, if given, in the output; it counts rejections in n_rej.
T=$(mktemp -d)
trap '[ -n "${KEEP_T:-}" ] || rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
CHECK="$BIN/fog-check"
[ -x "$CHECK" ] || fail "no $CHECK"
gen() { local name=$1; shift; "$@" > "$T/$name.log" 2>&1 || { cat "$T/$name.log"; fail "prover for $name did not prove: $*"; }; }
n_rej=0
tamper() {
  local name=$1 src=$2 want=$3 code=$4 text=${5:-}
  python3 - "$src" "$T/t_$name.json" "$code" <<'PY' || fail "tamper script $name"
import json, sys, math
src, dst, code = sys.argv[1], sys.argv[2], sys.argv[3]
def ulp_up(h):   return float.hex(math.nextafter(float.fromhex(h), math.inf))
def ulp_down(h): return float.hex(math.nextafter(float.fromhex(h), -math.inf))
def add(h, d):   return float.hex(float.fromhex(h) + d)
j = json.load(open(src))
exec(code)
json.dump(j, open(dst, "w"), indent=1)
PY
  "$CHECK" "$T/t_$name.json" > "$T/t_$name.log" 2>&1
  local rc=$?
  [ $rc -eq "$want" ] || { cat "$T/t_$name.log"; fail "tampered '$name' not rejected (exit $rc, expected $want)"; }
  if [ "$want" -eq 1 ]; then
    grep -q "^not confirmed: " "$T/t_$name.log" || { cat "$T/t_$name.log"; fail "no 'not confirmed:' line for '$name'"; }
    echo "rejected: $name: $(grep -m1 '^not confirmed: ' "$T/t_$name.log" | cut -c1-170)"
  else
    [ -z "$text" ] || grep -q -- "$text" "$T/t_$name.log" || { cat "$T/t_$name.log"; fail "'$name': the message does not name $text"; }
    echo "malformed: $name: $(grep -m1 'error' "$T/t_$name.log" | cut -c1-170)"
  fi
  n_rej=$((n_rej + 1))
}
