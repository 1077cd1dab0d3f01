#!/usr/bin/env bash
# CLI error handling: bad input -> exit code 2 and a one-line message naming the parameter;
# never NaN output, hang or crash. Usage: bash cli_errors.sh <bin-dir>
set -u
BIN="${1:?usage: cli_errors.sh <bin-dir>}"
FOG="$BIN/fog"
fail=0
n=0

# expect_error <name-in-message> <args...>
expect_error() {
  local name="$1"
  shift
  n=$((n + 1))
  local err rc
  err=$(timeout 20 "$FOG" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL: fog $* -> exit $rc (expected 2): $err"
    fail=1
  elif ! grep -qi -- "$name" <<<"$err"; then
    echo "FAIL: fog $* -> message does not name '$name': $err"
    fail=1
  elif [ "$(wc -l <<<"$err")" -gt 2 ]; then
    echo "FAIL: fog $* -> message longer than one line: $err"
    fail=1
  fi
}

for cmd in step orbit simulate; do
  # non-finite numbers
  expect_error tau-l "$cmd" --tau-l nan
  expect_error tau-r "$cmd" --tau-r inf
  expect_error phi "$cmd" --phi -inf
  expect_error "\-\-g:" "$cmd" --g 1e999
  # negative masses / lengths / gravity
  expect_error "invalid m" "$cmd" --m -70
  expect_error "invalid l" "$cmd" --l -0.6
  expect_error "invalid l" "$cmd" --l 0
  expect_error "invalid g" "$cmd" --g -9.8
  # theta_reset >= 0
  expect_error theta-reset "$cmd" --theta-reset 0
  expect_error theta-reset "$cmd" --theta-reset 0.1
  # negative torque amplitudes
  expect_error tau-l "$cmd" --tau-l -1
  # unknown flags and enum values
  expect_error bogus "$cmd" --bogus 1
  expect_error clock "$cmd" --clock sideways
done

# w >= 0, non-finite w, zero-length search windows for the map
expect_error "invalid w" step --w 0
expect_error "invalid w" step --w 0.3
expect_error "\-\-w" step --w nan
expect_error w0 orbit --w0 0
expect_error w0 orbit --w0 0.5
expect_error t-max step --t-max 0
expect_error t-max orbit --t-max 0
expect_error cell step --cell 0
expect_error steps orbit --steps 0

# simulate: windows, sample spacing, model, method, initial states
expect_error t-end simulate --t-end 0
expect_error t-end simulate --t-end -5
expect_error t-end simulate --t-end nan
expect_error dt simulate --dt 0
expect_error dt simulate --dt -0.01
expect_error dt simulate --t-end 1 --dt 2
expect_error model simulate --model quadruped
expect_error method simulate --method euler
expect_error stance-model simulate --stance-model sin
expect_error method simulate --method closed-form --stance-model ip-nonlinear
expect_error method simulate --model biped --method closed-form
expect_error theta0 simulate --theta0 nan
expect_error omega0 simulate --omega0 inf
expect_error theta1-0 simulate --model biped --theta1-0 nan
expect_error omega2-0 simulate --model biped --omega2-0 1000
expect_error swing-angle simulate --model biped --swing-angle sideways
expect_error rtol simulate --rtol 0

# a good call: JSON object with status, T, w_next
n=$((n + 1))
out=$("$FOG" step --tau-l 5 --tau-r 35 --phi -1.5707963267948966 --w -0.42 --json)
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "FAIL: fog step --json exit $rc"
  fail=1
elif ! /usr/bin/python3 -c '
import json, math, sys
d = json.loads(sys.argv[1])
assert d["status"] == "step", d
assert 0 < d["T"] < 5 and math.isfinite(d["T"]), d
assert d["w_next"] < 0 and math.isfinite(d["w_next"]), d
' "$out"; then
  echo "FAIL: fog step --json output: $out"
  fail=1
fi

# a good simulate call: no NaN anywhere, CSV header names every parameter
n=$((n + 1))
csv=$("$FOG" simulate --model ip --t-end 1 --dt 0.1)
if [ $? -ne 0 ] || grep -qi nan <<<"$csv" || ! grep -q "^# tau_l = " <<<"$csv" || ! grep -q "^t,theta,omega$" <<<"$csv"; then
  echo "FAIL: fog simulate CSV output"
  fail=1
fi

echo "cli_errors: $n checks, $([ $fail -eq 0 ] && echo all passed || echo FAILURES)"
exit $fail
