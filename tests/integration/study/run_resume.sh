#!/usr/bin/env bash
# shoal-study run: every case x method x family into one study directory, runs.csv
# with one row per run, case files that rerun alone in shoal-sim with the same
# result, and resumption: finished runs are reused (counted), damaged or missing
# ones are redone, and the outputs are identical.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/study_lib.sh"
study_setup study_run_resume
S=$SHOAL_BIN/shoal-study
D=$WORK/study

run_study() {
  "$S" run --family moving,static --cases 2 --methods shoal,zhao --set binn.A=5 --jobs 2 --out "$D" \
    >"$WORK/out.txt" 2>"$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "shoal-study run exited with $?"; }
  cat "$WORK/err.txt" >&2
}

# first invocation: 2 families x 2 cases x 2 methods
run_study
grep -q "8 runs: executed 8, reused 0, errors 0" "$WORK/err.txt" || shoal_fail "first run did not execute all 8 runs"
grep -q "^\[8/8 100% ETA 0s\]" "$WORK/err.txt" || shoal_fail "no plain progress lines on a non-terminal stderr"
grep -q $'\r' "$WORK/err.txt" && shoal_fail "progress bar redraws written to a non-terminal"
# each run's line says how it ended: "success, ..." or "no success: why" (an error would be "error: ...")
progress=$(grep '^\[[0-9]*/8 ' "$WORK/err.txt")
[[ $(wc -l <<<"$progress") == 8 ]] || shoal_fail "$(wc -l <<<"$progress") progress lines for 8 runs"
bad=$(grep -Ev '^\[[0-9]+/8 +[0-9]+% ETA [^]]+\] [a-z0-9-]+ [a-z-]+ binn\.A=5: (success, escape [0-9.]+ s, [0-9.]+ kJ|no success: .+)$' <<<"$progress" || true)
[[ -z $bad ]] || shoal_fail "progress lines neither 'success, ...' nor 'no success: ...': $bad"
study_csv_check "$D/runs.csv" 8
header=$(head -n1 "$D/runs.csv")
for col in family case_seed method overrides success escape_time_s energy_kj collisions lost_members \
           min_clearance_m path_length_total_m steps params_sha256 run_dir; do
  grep -q "\(^\|,\)$col\(,\|$\)" <<<"$header" || shoal_fail "runs.csv has no column $col"
done
[[ $(cut -d, -f5 "$D/runs.csv" | tail -n +2 | sort -u) == "binn.A=5" ]] || shoal_fail "overrides column is not binn.A=5 on every row"
for c in moving-001 moving-002 static-001 static-002; do
  [[ -f $D/cases/$c.yaml ]] || shoal_fail "cases/$c.yaml missing"
  for m in shoal zhao; do
    [[ -f $D/runs/$c/$m+binn.A=5/summary.json ]] || shoal_fail "runs/$c/$m+binn.A=5/summary.json missing"
  done
done
shoal_pass "8 runs, 4 case files, one run directory per case x method"

# a case reruns alone in shoal-sim with the run's params and gives the same summary
"$SHOAL_BIN/shoal-sim" --scenario "$D/cases/moving-002.yaml" --params "$D/runs/moving-002/zhao+binn.A=5/params.yaml" \
  --method zhao --out "$WORK/alone" --no-pictures --quiet
cmp "$WORK/alone/summary.json" "$D/runs/moving-002/zhao+binn.A=5/summary.json" \
  || shoal_fail "rerunning cases/moving-002.yaml alone gives a different summary.json (shoal-sim and shoal-study built from the same sources?)"
shoal_pass "cases/moving-002.yaml reruns alone in shoal-sim with an identical summary.json"

# second invocation: nothing redone, identical outputs, run directories untouched
before=$(study_digest "$D")
touch "$WORK/marker"
sleep 1
run_study
grep -q "8 runs: executed 0, reused 8, errors 0" "$WORK/err.txt" || shoal_fail "second run redid runs"
[[ -z $(find "$D/runs" -newer "$WORK/marker" -type f) ]] || shoal_fail "second run rewrote files in runs/"
[[ $(study_digest "$D") == "$before" ]] || shoal_fail "outputs changed on the second run"
shoal_pass "second invocation: executed 0, reused 8, every file identical"

# damage: a missing summary, a torn summary, a foreign params digest -> exactly those redone
rm "$D/runs/moving-001/shoal+binn.A=5/summary.json"
head -c 40 "$D/runs/static-002/zhao+binn.A=5/summary.json" >"$WORK/torn" && mv "$WORK/torn" "$D/runs/static-002/zhao+binn.A=5/summary.json"
sed -i 's/"params_sha256": "[0-9a-f]*"/"params_sha256": "0000"/' "$D/runs/static-001/shoal+binn.A=5/summary.json"
sed -i 's/"engine": "[0-9a-f]*"/"engine": "0000"/' "$D/runs/moving-002/shoal+binn.A=5/study_run.json"
rm "$D/runs/static-001/zhao+binn.A=5/study_run.json"
run_study
grep -q "8 runs: executed 5, reused 3, errors 0" "$WORK/err.txt" || shoal_fail "damaged runs were not (all, only) redone"
[[ $(study_digest "$D") == "$before" ]] || shoal_fail "redone runs differ from the first ones"
shoal_pass "missing, torn, other-parameter, other-engine and unmarked results redone (5), the rest reused (3), outputs identical"

# other parameters are other runs
"$S" run --family moving --cases 2 --methods shoal --set binn.A=10 --jobs 2 --out "$D" 2>"$WORK/err.txt"
grep -q "2 runs: executed 2, reused 0" "$WORK/err.txt" || shoal_fail "a new --set value reused old runs"
# and an override equal to the default is the default run
"$S" run --family moving --cases 1 --methods shoal --jobs 1 --out "$D" 2>"$WORK/err.txt"
default_a=$(awk '/^binn:/{g=1;next} /^[a-z]/{g=0} g && $1=="A:"{print $2}' "$D/runs/moving-001/shoal/params.yaml")
"$S" run --family moving --cases 1 --methods shoal --set "binn.A=$default_a" --jobs 1 --out "$D" 2>"$WORK/err.txt"
grep -q "1 runs: executed 0, reused 1" "$WORK/err.txt" || shoal_fail "--set binn.A=$default_a (the default) did not reuse the default run"
shoal_pass "new parameters run anew; an override equal to the default reuses the default run"
