#!/usr/bin/env bash
# fog variability / predictability / shrinking: --help, bad input (exit 2 naming the flag), CSV
# header recording the parameters, output independent of --threads, shards merging to the
# unsharded run, summaries. Small grids (seconds). Usage: bash clinical.sh <bin-dir>
. "$(dirname "$0")/lib/checkpoint.sh"
set -u
BIN="${1:?usage: clinical.sh <bin-dir>}"
FOG="$BIN/fog"
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
CERT="$HERE/../../paper/report/certificates/cascade_levels.json"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

expect_error() {  # <name-in-message> <args...>
  local name="$1"
  shift
  local err rc
  err=$(timeout 30 "$FOG" "$@" -q 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -eq 2 ] || { bad "fog $* -> exit $rc (expected 2): $err"; return; }
  grep -qi -- "$name" <<<"$err" || bad "fog $* -> message does not name '$name': $err"
}

for c in variability predictability shrinking; do
  "$FOG" "$c" --help >/dev/null || bad "fog $c --help"
done
expect_error q-steps variability --q-steps 0
expect_error param variability --param nope
expect_error param2 variability --param2 phi
expect_error q-from variability --param tau_l --q-from -1
expect_error keep variability --keep 0
expect_error w0 variability --w0 0.5
expect_error cascade variability --cascade "$T/missing.json"
expect_error phi-k variability --phi-k 1,x
expect_error phi-inf variability --phi-inf nan
expect_error threads variability --threads -2
expect_error eps-from predictability --eps-from 0.5
expect_error eps-to predictability --eps-to 0
expect_error members predictability --members 1
expect_error w-from predictability --w-from 0
expect_error max-steps predictability --max-steps 0
expect_error lambda predictability --lambda -1
expect_error summary predictability --summary "$T/s.csv"
expect_error model shrinking --model robot
expect_error "\bk\b" shrinking --k 1
expect_error w0-from shrinking --w0-from 0.1
expect_error tl-from shrinking --tl-from -1
expect_error t-end shrinking --t-end 0
expect_error shard shrinking --shard 2/2
echo '{"levels": 3}' >"$T/bad.json"
expect_error levels variability --cascade "$T/bad.json"

# variability: header records the parameters and the cascade marks; threads do not matter
V=(variability --param tau_l --q-from 2 --q-to 8 --q-steps 4 --param2 tau_r --q2-from 25 --q2-to 45 --q2-steps 3
   --iterations 400 --keep 100 --max-period 25 --lyap-steps 100 --cascade "$CERT" -q)
"$FOG" "${V[@]}" --threads 1 -o "$T/v1.csv" || bad "variability run"
"$FOG" "${V[@]}" --threads 2 -o "$T/v2.csv" || bad "variability run (2 threads)"
cmp -s "$T/v1.csv" "$T/v2.csv" || bad "variability output depends on --threads"
for key in "tau_l = swept" "tau_r = swept" "phi = " "m = 70" "iterations = 400" "keep = 100" "phi_1 = " "phi_inf = "; do
  grep -q "^# $key" "$T/v1.csv" || bad "variability header lacks '# $key'"
done
[ "$(grep -vc '^#' "$T/v1.csv")" -eq 13 ] || bad "variability: expected 12 rows + column line"
grep -qi nan "$T/v1.csv" && bad "variability output contains nan"
# shards merge to the unsharded file
"$FOG" "${V[@]}" --threads 1 --shard 0/2 -o "$T/s0.csv" && "$FOG" "${V[@]}" --threads 1 --shard 1/2 -o "$T/s1.csv" &&
  "$FOG" merge-shards "$T/s1.csv" "$T/s0.csv" -o "$T/m.csv" || bad "variability shards"
cmp -s "$T/m.csv" "$T/v1.csv" || bad "merged variability shards differ from the unsharded run"

# resume: a variability run killed with SIGKILL once a checkpoint holds a row, resumed with another
# thread count, equals an uninterrupted run byte for byte (~1-2 s of work on one core)
R=(variability --q-from -1.6 --q-to -0.7 --q-steps 60 --iterations 20000 --keep 500 --lyap-steps 1000 -q)
kill_and_resume "$FOG" "$T" variability 0.1 "${R[@]}" || fail=1

# predictability: summary per eps; the most uncertain eps first
"$FOG" predictability --tau-l 4.25 --tau-r 27 --w-count 40 --eps-steps 3 --max-steps 200 -q -o "$T/p.csv" \
  --summary "$T/ps.csv" || bad "predictability run"
grep -q "^eps,n,uncertain,frac_uncertain,median,q1,q3,mean_ftle,lambda,predicted$" "$T/ps.csv" || bad "predictability summary columns"
[ "$(grep -vc '^#' "$T/ps.csv")" -eq 4 ] || bad "predictability summary: expected 3 eps rows"
grep -q "^# members = 3" "$T/p.csv" || bad "predictability header lacks members"

# shrinking: IP and biped summaries
"$FOG" shrinking --tl-steps 2 --tr-steps 2 --w0-steps 10 -q -o "$T/sh.csv" --summary "$T/shs.csv" || bad "shrinking ip"
grep -q "^ip,40," "$T/shs.csv" || bad "shrinking ip summary: $(cat "$T/shs.csv" | tail -1)"
"$FOG" shrinking --model biped --tl-steps 1 --tr-steps 1 --w0-steps 3 -q -o "$T/shb.csv" --summary "$T/shbs.csv" ||
  bad "shrinking biped"
grep -q "^# omega2_0 = 2" "$T/shb.csv" || bad "biped run does not use Fig. 5's omega2^0 = 2"
grep -q "^biped,3," "$T/shbs.csv" || bad "shrinking biped summary"

[ "$fail" -eq 0 ] && echo "clinical.sh: all checks passed"
exit "$fail"
