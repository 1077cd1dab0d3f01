#!/usr/bin/env bash
# fog-check catches a WRONG PROVER, not only a tampered file (issue 12). A second build of the
# provers with every deliberate fault compiled in (-DFOG_FAULT=ALL; each fires when the env var
# FOG_FAULT names it) certifies false facts; fog-check (the normal build) must reject every one:
#   forcing_sign   (ip_model.hpp: the push-off amplitude B with the wrong sign)
#   round_inward   (interval.cpp: exp returns one point, exp(lo) (1 + 1e-12): an inward, biased enclosure)
#   nf_sign        (flip_normal_form.cpp: the normal-form coefficient c with the wrong sign)
#   covering_edges (covering.cpp: every covering relation reported as proven)
# Control: the same faulty build WITHOUT the env var writes certificates fog-check confirms.
# Usage: bash faults.sh <source-dir> <fault-build-dir> <bin-dir of the normal build>. Exit 0 = pass.
set -u
SRC=${1:?}; FB=${2:?}; BIN=${3:?}
fail() { echo "FAIL: $*"; exit 1; }
CHECK="$BIN/fog-check"
[ -x "$CHECK" ] || fail "no $CHECK"
LAUNCH=""
command -v ccache > /dev/null && LAUNCH="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
cmake -S "$SRC" -B "$FB" -DCMAKE_BUILD_TYPE=Release -DFOG_BUILD_BENCH=OFF -DFOG_FAULT=ALL $LAUNCH > "$FB.configure.log" 2>&1 \
  || { tail -20 "$FB.configure.log"; fail "configure of the fault build"; }
cmake --build "$FB" -j2 --target prove-step prove-periodic-orbit prove-horseshoe prove-cascade > "$FB.build.log" 2>&1 \
  || { tail -30 "$FB.build.log"; fail "build of the fault build"; }
FBIN="$FB/bin"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
n=0
# run <fault> <name> <prover args...>: the faulty prover must certify (exit 0), fog-check must reject (exit 1)
run() {
  local fault=$1 name=$2; shift 2
  FOG_FAULT=$fault "$@" > "$T/$name.prove.log" 2>&1 || { tail -5 "$T/$name.prove.log"; fail "$name: the faulty prover did not certify (nothing to show)"; }
  "$CHECK" "$T/$name.json" > "$T/$name.check.log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || { cat "$T/$name.check.log"; fail "$name: fog-check exit $rc on a certificate of the faulty prover (fault $fault), expected 1"; }
  echo "fault $fault: rejected: $(grep -m1 '^not confirmed: ' "$T/$name.check.log" | cut -c1-170)"
  n=$((n + 1))
}
control() {
  local name=$1; shift
  env -u FOG_FAULT "$@" > "$T/$name.prove.log" 2>&1 || { tail -5 "$T/$name.prove.log"; fail "control $name: prover failed"; }
  "$CHECK" "$T/$name.json" > "$T/$name.check.log" 2>&1 || { cat "$T/$name.check.log"; fail "control $name: fog-check rejects the fault build's certificate without a fault"; }
}
control ctl_step    "$FBIN/prove-step" --w -0.42 --w-hi -0.41 --certificate "$T/ctl_step.json"
control ctl_hs      "$FBIN/prove-horseshoe" --certificate "$T/ctl_hs.json"
control ctl_c3      "$FBIN/prove-cascade" --guess "$SRC/proofs/data/cascade_guess.json" --levels 2 --no-chaos --no-windows --out "$T/ctl_c3.json" --quiet
run forcing_sign   fs_step  "$FBIN/prove-step" --w -0.42 --certificate "$T/fs_step.json"
run forcing_sign   fs_box   "$FBIN/prove-step" --w -0.42 --w-hi -0.41 --certificate "$T/fs_box.json"
run round_inward   ri_step  "$FBIN/prove-step" --w -0.42 --certificate "$T/ri_step.json"
run round_inward   ri_p3    "$FBIN/prove-periodic-orbit" --period 3 --certificate "$T/ri_p3.json"
run nf_sign        nf_c3    "$FBIN/prove-cascade" --guess "$SRC/proofs/data/cascade_guess.json" --levels 2 --no-chaos --no-windows --out "$T/nf_c3.json" --quiet
run covering_edges ce_hs    "$FBIN/prove-horseshoe" --certificate "$T/ce_hs.json"
echo "fog-check rejected $n certificates of faulty provers (4 faults); controls confirmed"
[ $n -ge 4 ] || fail "too few fault cases"
