#!/usr/bin/env bash
# The library's layering, checked from the code (exit 0 = pass):
#  1. every public header of lib/include/fog/ is classified below as model / util (usable by the
#     rigorous side) or exploration (fog_explore: double-precision algorithms, NOT rigorous), so a
#     new header cannot escape the rule;
#  2. no file of the rigorous library (lib/include/fog/rigorous/, lib/src/rigorous/) and no proof
#     program (proofs/) includes an exploration header, and the double step map fog/step_map.hpp
#     only through fog/rigorous/guess_step.hpp (untrusted guesses);
#  3. no proof or checker executable links fog_explore (read from CMake's link lines in the build).
# Usage: bash layering.sh <bin-dir>   (the build directory is its parent)
set -u
BIN="${1:?usage: $0 <bin-dir>}"
BUILD="$(cd "$BIN/.." && pwd)"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
fail() { echo "FAIL: $*" >&2; exit 1; }

MODEL="biped.hpp ip_model.hpp params.hpp scalar.hpp step_map.hpp step_model.hpp taylor.hpp value.hpp value_mpfr.hpp io.hpp cli_flags.hpp"
EXPLORE="bvp.hpp clinical.hpp dynamics.hpp dynamics_runs.hpp simulate.hpp sweep.hpp landscape_verified.hpp noise.hpp"

for h in "$ROOT"/lib/include/fog/*.hpp; do
  b=$(basename "$h")
  case " $MODEL $EXPLORE " in *" $b "*) ;; *) fail "lib/include/fog/$b is neither a model/util nor an exploration header: classify it in tests/cli/layering.sh" ;; esac
done

bad=0
for b in $EXPLORE; do
  hits=$(grep -rln --include='*.hpp' --include='*.cpp' "#include \"fog/$b\"" "$ROOT/lib/include/fog/rigorous" "$ROOT/lib/src/rigorous" "$ROOT/proofs" 2>/dev/null)
  if [ -n "$hits" ]; then echo "exploration header fog/$b included by: $hits" >&2; bad=1; fi
done
# the model headers must not pull exploration headers in either (transitively, one level is enough:
# model headers include only model headers)
for b in $MODEL; do
  for e in $EXPLORE; do
    grep -q "#include \"fog/$e\"" "$ROOT/lib/include/fog/$b" && { echo "model header fog/$b includes exploration fog/$e" >&2; bad=1; }
  done
done
# the double step map (fog::step, a model header) reaches the rigorous side through one bridge,
# fog/rigorous/guess_step.hpp (untrusted guesses), and no other file there includes it
hits=$(grep -rln --include='*.hpp' --include='*.cpp' '#include "fog/step_map.hpp"' "$ROOT/lib/include/fog/rigorous" "$ROOT/lib/src/rigorous" \
  "$ROOT/proofs" 2>/dev/null | grep -v '/lib/include/fog/rigorous/guess_step.hpp$')
if [ -n "$hits" ]; then echo "fog/step_map.hpp (the double step map) included outside fog/rigorous/guess_step.hpp by: $hits" >&2; bad=1; fi
[ $bad -eq 0 ] || fail "the rigorous side includes exploration code"

n=0
for d in "$BUILD"/proofs/CMakeFiles/*.dir; do
  [ -f "$d/link.txt" ] || continue
  n=$((n + 1))
  grep -q "libfog_explore" "$d/link.txt" && fail "$(basename "$d" .dir) links fog_explore"
done
[ $n -ge 6 ] || fail "found link lines of only $n proof targets under $BUILD/proofs (expected every prove-*/check-*)"
# control: the check can see fog_explore where it is linked
grep -q "libfog_explore" "$BUILD"/apps/CMakeFiles/fog.dir/link.txt || fail "control: fog's link line does not show fog_explore"
echo "layering: $n proof/checker targets link only the rigorous side; no rigorous file includes an exploration header"
