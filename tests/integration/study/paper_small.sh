#!/usr/bin/env bash
# shoal-study paper --cases 2 regenerates the whole report from nothing: every
# table, figure and file, runs.csv with one row per planned run; a second
# invocation redoes nothing and writes identical outputs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/study_lib.sh"
study_setup study_paper_small
K=2
D=$WORK/paper

"$SHOAL_BIN/shoal-study" paper --cases $K --jobs 2 --out "$D" >"$WORK/out.txt" 2>"$WORK/err.txt" \
  || { cat "$WORK/err.txt" >&2; shoal_fail "shoal-study paper exited with $?"; }
tail -n 3 "$WORK/err.txt" >&2

# the runs: Table I 6 methods + Fig. 7 3 methods (paper, shoal, fixed-ratio) x 2 more families, the A and mu sweeps
# (a value equal to the default is the Table I run), 3 sigma runs
value_of() { awk -v k="$2" '/^binn:/{g=1;next} /^[a-z]/{g=0} g && $1==k":"{print $2}' "$1"; }
a_default=$(value_of "$D/params.yaml" A)
mu_default=$(value_of "$D/params.yaml" mu)
a_extra=6
mu_extra=4
for a in 1 5 10 15 20 40; do [[ $(awk -v x="$a" -v y="$a_default" 'BEGIN{print (x==y)}') == 1 ]] && a_extra=5; done
for m in 0.1 0.5 1 5; do [[ $(awk -v x="$m" -v y="$mu_default" 'BEGIN{print (x==y)}') == 1 ]] && mu_extra=3; done
expected=$((K * (6 + 6 + a_extra + mu_extra) + 3))
grep -q "$expected runs: executed $expected, reused 0, errors 0" "$WORK/err.txt" \
  || shoal_fail "expected $expected runs executed (A=$a_default, mu=$mu_default)"
study_csv_check "$D/runs.csv" "$expected"
[[ $(study_csv_fields "$D/runs.csv" | head -n1) -eq 25 ]] || shoal_fail "runs.csv does not have 25 columns"
for m in paper shoal fixed-ratio zhao novak berlinger; do
  n=$(awk -F, -v m="$m" '$1=="moving" && $4==m && $5==""' "$D/runs.csv" | wc -l)
  [[ $n -eq $K ]] || shoal_fail "runs.csv: $n default moving rows for $m, expected $K"
done
[[ $(awk -F, '$1=="clearance"' "$D/runs.csv" | wc -l) -eq 3 ]] || shoal_fail "runs.csv: not 3 clearance (sigma) rows"
[[ $(ls "$D/cases" | wc -l) -eq $((3 * K + 1)) ]] || shoal_fail "cases/: not 3 x $K generated cases + the clearance case"
shoal_pass "$expected runs, one row each"

for f in report.md report.html params.yaml tables/table1.csv tables/fig7.csv tables/table2.csv tables/table3.csv \
         tables/fig10.csv tables/fig11b.csv; do
  [[ -s $D/$f ]] || shoal_fail "$f is missing or empty"
done
study_csv_check "$D/tables/table1.csv" 6
study_csv_check "$D/tables/fig7.csv" 9
study_csv_check "$D/tables/table2.csv" 6
study_csv_check "$D/tables/table3.csv" 4
study_csv_check "$D/tables/fig10.csv" 3
study_csv_check "$D/tables/fig11b.csv" 2
figures="table1_success table1_time table1_energy fig7_time fig7_energy table2_time table2_energy table3_time
         table3_energy fig10_clearance fig10_run_sigma-1.4 fig10_run_sigma-0.5 fig10_run_sigma-0.1 fig11b_aligned
         example_paper example_shoal example_fixed-ratio example_zhao example_novak example_berlinger"
for f in $figures; do
  [[ -s $D/figures/$f.svg ]] || shoal_fail "figures/$f.svg is missing"
  grep -q "<svg" "$D/figures/$f.svg" || shoal_fail "figures/$f.svg is not SVG"
  if command -v rsvg-convert >/dev/null; then
    [[ -s $D/figures/$f.png ]] || shoal_fail "figures/$f.png missing although rsvg-convert is installed"
  fi
  grep -q "figures/$f.svg" "$D/report.md" || shoal_fail "report.md does not show figures/$f.svg"
done
shoal_pass "tables and figures written, every figure in report.md"

# the report: the paper's numbers beside ours, every section, HTML self-contained
for s in "Table I" "Fig. 7" "Table II" "Table III" "Fig. 10" "Fig. 11b" "Where we agree with the paper and where we differ"; do
  grep -q "$s" "$D/report.md" || shoal_fail "report.md has no '$s'"
  grep -q "$s" "$D/report.html" || shoal_fail "report.html has no '$s'"
done
for n in 216.71 87.2 132.12 125.62 62.5 116.45 42.7 118.51 120.59; do
  grep -q "$n" "$D/report.md" || shoal_fail "report.md does not quote the paper's $n"
done
grep -q "(n=" "$D/report.md" || shoal_fail "report.md gives no run counts"
[[ $(grep -c "<svg" "$D/report.html") -ge 19 ]] || shoal_fail "report.html does not inline the figures"
grep -Eq '(src|href)="(https?:|figures/)' "$D/report.html" && shoal_fail "report.html refers to external files"
shoal_pass "report.md and a self-contained report.html with the paper's numbers"

# second invocation: nothing redone, identical outputs
before=$(study_digest "$D")
"$SHOAL_BIN/shoal-study" paper --cases $K --jobs 2 --out "$D" >"$WORK/out.txt" 2>"$WORK/err.txt" \
  || { cat "$WORK/err.txt" >&2; shoal_fail "second shoal-study paper exited with $?"; }
grep -q "$expected runs: executed 0, reused $expected, errors 0" "$WORK/err.txt" || shoal_fail "the second invocation redid runs"
after=$(study_digest "$D")
if [[ $after != "$before" ]]; then
  diff <(echo "$before") <(echo "$after") >&2 || true
  shoal_fail "outputs of the second invocation differ"
fi
shoal_pass "second invocation: executed 0, reused $expected, every output identical"
