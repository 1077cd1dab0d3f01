#!/usr/bin/env bash
# The committed cascade certificate proofs/data/cascade_certificate_k6.json (6 levels, their
# windows, 8 horseshoes of both variants with n up to 16, written by prove-cascade in IntervalD)
# must be ACCEPTED by the independent checker check-certificate (IntervalMP, 128 bits), every
# item re-verified (~40 s: the n = 16 horseshoe's continuity proof dominates).
# Usage: bash cascade_certificate_k6.sh <bin-dir>. Exit 0 = pass.
set -u
BIN=${1:?usage: cascade_certificate_k6.sh <bin-dir>}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN/check-certificate" "$ROOT/proofs/data/cascade_certificate_k6.json" > "$T/k6.log" 2>&1
rc=$?
[ $rc -eq 0 ] || { cat "$T/k6.log"; fail "committed proofs/data/cascade_certificate_k6.json rejected (exit $rc)"; }
grep -q "^ACCEPTED" "$T/k6.log" || fail "no ACCEPTED line"
for k in 1 2 3 4 5 6; do grep -q "^\[PASS\] level $k:" "$T/k6.log" || fail "level $k not checked"; done
for w in 0 1 2 3 4 5; do grep -q "^\[PASS\] window $w:" "$T/k6.log" || fail "window $w not checked"; done
for k in 2 3 4 5; do grep -q "^\[PASS\] delta_$k:" "$T/k6.log" || fail "delta_$k not checked"; done
[ "$(grep -c '^\[PASS\] chaos phi=' "$T/k6.log")" -eq 8 ] || { cat "$T/k6.log"; fail "expected 8 horseshoes checked"; }
grep -q "^\[PASS\] chaos phi=-1.37:" "$T/k6.log" || fail "chaos at the paper's phi = -1.37 not checked"
echo "cascade_certificate_k6: all checks passed"
