#!/usr/bin/env bash
# Reproduction report end to end (quick grids): paper/make_all.sh --quick into a temp dir, then
# paper/check_report.py re-derives every number of report_numbers.json from the data with its own
# code and checks that every figure REPORT.md references exists (PNG + PDF).
# Usage: bash report.sh <bin-dir>. Exit 0 = pass. Proof binaries that are not built are reported
# as "not available" by make_all.sh and their parts of the report are skipped (said below).
set -u
BIN=${1:?usage: report.sh <bin-dir>}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
PY=/usr/bin/python3
[ -x "$PY" ] || { echo "SKIP: $PY (Debian python3 with matplotlib) not installed"; exit 0; }
"$PY" -c "import matplotlib, numpy" 2>/dev/null || { echo "FAIL: $PY lacks matplotlib/numpy"; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for p in prove-default prove-periodic-orbit prove-horseshoe prove-cascade prove-step check-certificate; do
  [ -x "$BIN/$p" ] || echo "note: $p not built: its part of the report is skipped (\"not available\")"
done
bash "$ROOT/paper/make_all.sh" --quick --bin "$BIN" --out "$T/out" > "$T/make_all.log" 2>&1 \
  || { tail -n 30 "$T/make_all.log"; fail "make_all.sh --quick failed"; }
grep -q "not available" "$T/make_all.log" && grep "not available" "$T/make_all.log" | sed 's/^/note: /'
[ -s "$T/out/REPORT.md" ] || fail "no REPORT.md"
"$PY" "$ROOT/paper/check_report.py" --dir "$T/out" || fail "report numbers or figures do not match the data"

# the check must be able to fail: a changed number and a missing figure are both detected
cp -r "$T/out" "$T/bad"
"$PY" - "$T/bad/report_numbers.json" <<'PY' || fail "tamper script"
import json, sys
j = json.load(open(sys.argv[1]))
j["fig09.phi_chaos"] = (j["fig09.phi_chaos"] or 0) + 1e-3
json.dump(j, open(sys.argv[1], "w"))
PY
"$PY" "$ROOT/paper/check_report.py" --dir "$T/bad" > "$T/bad.log" 2>&1 && fail "a changed number was not detected"
grep -q "fig09.phi_chaos" "$T/bad.log" || fail "the changed number is not named"
cp -r "$T/out" "$T/bad2"
rm "$T/bad2/figures/fig09_bifurcation.png"
"$PY" "$ROOT/paper/check_report.py" --dir "$T/bad2" > "$T/bad2.log" 2>&1 && fail "a missing figure was not detected"
# the statement checks must be able to fail too: each old wrong statement, put back into the
# report, is detected (covering relations read as an edge list, freezing "alternating" in Fig. 9,
# "now a theorem", a Fig. 8 swing leg, a freezing boundary from another grid)
tamper_text() {  # tamper_text <name> <python expression on the text t> <expected message part>
  rm -rf "$T/bad3"
  cp -r "$T/out" "$T/bad3"
  "$PY" -c 'import sys
p = sys.argv[1]
t = open(p).read()
u = eval(sys.argv[2])
if u == t:
    sys.exit("tamper " + sys.argv[3] + " did not change the text")
open(p, "w").write(u)' "$T/bad3/REPORT.md" "$2" "$1" || fail "tamper $1"
  "$PY" "$ROOT/paper/check_report.py" --dir "$T/bad3" > "$T/bad3.log" 2>&1 && fail "tampered statement not detected: $1"
  grep -q "$3" "$T/bad3.log" || fail "tampered statement $1 detected without naming it: $(grep FAIL "$T/bad3.log" | head -3)"
}
tamper_text coverings 't.replace("I1->I2, I2->I1, I2->I2", "I1->I2, I2->I2")' "covering relations"
tamper_text fig9 't.replace("Below the accumulation point chaos and periodic windows", "Below the accumulation point chaos, periodic windows and freezing alternate; windows")' "freezing alternates"
tamper_text theorem 't.replace("yes: a theorem of the model", "yes, now a theorem of the model")' "now a theorem"
tamper_text swingleg 't.replace("(the IP has no swing leg; a walk either freezes or walks the whole window)", ", xx: the swing leg diverged (fell over)")' "swing leg"
tamper_text freezing 't.replace("freezing boundary |w| = ", "freezing boundary |w| = 0.3788 or ", 1)' "freezing boundary 0.3788"

# determinism: the report's numbers do not change when the report is regenerated
cp "$T/out/report_numbers.json" "$T/numbers1.json"
"$PY" "$ROOT/paper/make_report.py" --dir "$T/out" > /dev/null || fail "make_report.py rerun"
cmp -s "$T/numbers1.json" "$T/out/report_numbers.json" || fail "regenerating the report changed its numbers"
# determinism: a second run of make_all.sh gives the same numbers (apart from its run time)
bash "$ROOT/paper/make_all.sh" --quick --bin "$BIN" --out "$T/out2" > "$T/make_all2.log" 2>&1 || fail "second make_all.sh --quick run failed"
"$PY" - "$T/out/report_numbers.json" "$T/out2/report_numbers.json" <<'PY' || fail "two runs of make_all.sh gave different report numbers"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
diff = [k for k in sorted(set(a) | set(b)) if k != "run.seconds" and a.get(k) != b.get(k)]
if diff:
    print("differing numbers:", ", ".join(diff[:20]))
    sys.exit(1)
PY
echo "report: all checks passed ($(grep -c . "$T/out/status.csv") steps)"
