#!/usr/bin/env bash
# shoal-study calibrate: a tiny search (2 evaluations, 2 tuning cases per
# family) writes a log and a report that agree with each other and with the
# evaluation runs; a second invocation answers every evaluation from the log
# and writes the same report; bad input is refused before anything runs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/study_lib.sh"
study_setup study_calibrate_small
command -v jq >/dev/null || shoal_fail "jq is not installed (deploy/install-deps.sh)"
S=$SHOAL_BIN/shoal-study
D=$WORK/cal

calibrate() {
  "$S" calibrate --families moving,static --tuning-cases 2 --evaluation-cases 2 --evaluations 2 --jobs 2 --out "$D" "$@" \
    >"$WORK/out.txt" 2>"$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "shoal-study calibrate exited with $?"; }
}

calibrate
for f in search.json evaluations.jsonl evaluations.csv report.json report.md evaluation/runs.csv; do
  [[ -s $D/$f ]] || shoal_fail "$f is missing or empty"
done
[[ $(grep -c . "$D/evaluations.jsonl") -eq 2 ]] || shoal_fail "evaluations.jsonl: $(grep -c . "$D/evaluations.jsonl") lines, expected 2"
study_csv_check "$D/evaluations.csv" 2
study_csv_check "$D/evaluation/runs.csv" 8   # (best + base) x 2 families x 2 cases
shoal_pass "log (2 evaluations), report and evaluation runs written"

# evaluation 0 is the base: the paper-as-written overrides, 4 tuning runs
[[ $(jq -s '.[0].runs' "$D/evaluations.jsonl") -eq 4 ]] || shoal_fail "evaluation 0 did not run 4 tuning cases"
jq -e '.base | test("defaults of method paper")' "$D/search.json" >/dev/null ||
  shoal_fail "the default base is not the paper as written"
jq -s -e '[.[].cases[].case] | unique == ["moving-20001","moving-20002","static-20001","static-20002"]' \
  "$D/evaluations.jsonl" >/dev/null || shoal_fail "the tuning runs are not moving/static 20001-20002"

# the report's best is the log's best (most successes, then the shorter mean escape)
best_index=$(jq -s 'map(select(.repeat_of == null)) | sort_by([-.successes, (.mean_escape_s // 0), .index]) | .[0].index' \
  "$D/evaluations.jsonl")
[[ $(jq '.top[0].evaluation' "$D/report.json") -eq $best_index ]] || shoal_fail "report's best is not evaluation $best_index"
[[ $(jq '.best.tuning.successes' "$D/report.json") -eq $(jq -s ".[$best_index].successes" "$D/evaluations.jsonl") ]] ||
  shoal_fail "report's tuning successes differ from the log's"
[[ $(jq -c '.best.setting' "$D/report.json") == $(jq -s -c ".[$best_index].setting" "$D/evaluations.jsonl") ]] ||
  shoal_fail "report's best setting differs from the log's"
csv_successes=$(awk -F, -v i="$best_index" 'NR > 1 && $1 == i { print $4 }' "$D/evaluations.csv")
[[ $csv_successes -eq $(jq '.best.tuning.successes' "$D/report.json") ]] || shoal_fail "evaluations.csv disagrees with the report"
shoal_pass "report's best = log's best (evaluation $best_index, $csv_successes/4 on the tuning seeds)"

# the report's evaluation figures are the evaluation runs: seeds 30001-30002, never a tuning seed
count_successes() {  # successful runs of evaluation/runs.csv whose run directory starts with $1
  python3 -c 'import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["run_dir"].startswith(sys.argv[2])]
print(sum(r["success"] == "true" for r in rows))' "$D/evaluation/runs.csv" "$1"
}
ev_best=$(count_successes evaluation/best/)
ev_base=$(count_successes evaluation/base/)
[[ $(jq '.best.evaluation.successes' "$D/report.json") -eq $ev_best ]] ||
  shoal_fail "report's evaluation successes $(jq '.best.evaluation.successes' "$D/report.json"), runs.csv $ev_best"
[[ $(jq '.base_parameters.evaluation.successes' "$D/report.json") -eq $ev_base ]] || shoal_fail "base evaluation disagrees"
[[ $(jq '.best.evaluation.runs' "$D/report.json") -eq 4 ]] || shoal_fail "best was not run on 4 evaluation cases"
grep -q ',2000[12],' "$D/evaluation/runs.csv" && shoal_fail "a tuning seed is among the evaluation runs"
lo=$(jq '.best.evaluation.wilson95[0]' "$D/report.json")
hi=$(jq '.best.evaluation.wilson95[1]' "$D/report.json")
rate=$(jq '.best.evaluation.success_rate' "$D/report.json")
awk -v lo="$lo" -v hi="$hi" -v r="$rate" 'BEGIN { exit !(lo <= r && r <= hi && lo >= 0 && hi <= 1) }' ||
  shoal_fail "Wilson interval [$lo, $hi] does not hold the rate $rate"
grep -q "Wilson 95 %" "$D/report.md" || shoal_fail "report.md has no Wilson interval"
grep -q "## Top settings on the tuning seeds" "$D/report.md" || shoal_fail "report.md has no top settings"
shoal_pass "evaluation: best $ev_best/4, base $ev_base/4 on unseen seeds, Wilson [$lo, $hi]"

# resumed: every evaluation answered from the log, the same log and report
before=$(sha256sum "$D/evaluations.jsonl" | cut -d' ' -f1)
results=$(jq -c 'del(.wall_s)' "$D/evaluations.jsonl")
jq 'del(.command)' "$D/report.json" >"$WORK/report1.json"
calibrate
grep -q "2 evaluations answered from the log" "$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "resume ran the search again"; }
[[ $(sha256sum "$D/evaluations.jsonl" | cut -d' ' -f1) == "$before" ]] || shoal_fail "resume changed the log"
diff <(jq 'del(.command)' "$D/report.json") "$WORK/report1.json" >&2 || shoal_fail "resume changed the report"
shoal_pass "resume: answered from the log, same report"

# a torn last line (an interrupted append) is dropped and that evaluation run again, to the same result
head -c -20 "$D/evaluations.jsonl" >"$WORK/torn" && cp "$WORK/torn" "$D/evaluations.jsonl"
calibrate
grep -q "torn last line" "$WORK/err.txt" || shoal_fail "a torn log line was not reported"
[[ $(jq -c 'del(.wall_s)' "$D/evaluations.jsonl") == "$results" ]] || shoal_fail "the redone evaluation differs (its time aside)"
[[ $(grep -c . "$D/evaluations.jsonl") -eq 2 ]] || shoal_fail "after the torn line the log has $(grep -c . "$D/evaluations.jsonl") lines"
shoal_pass "torn log line redone"

# another search into the same directory is refused, and so are overlapping seed ranges
rc=0
"$S" calibrate --tuning-cases 3 --evaluations 2 --out "$D" >"$WORK/out.txt" 2>"$WORK/err.txt" || rc=$?
[[ $rc -eq 2 ]] && grep -q "tuning_cases: the directory holds a search" "$WORK/err.txt" ||
  { cat "$WORK/err.txt" >&2; shoal_fail "a different search into the same --out: exit $rc"; }
rc=0
"$S" calibrate --tuning-first-seed 100 --evaluation-first-seed 105 --out "$WORK/overlap" >"$WORK/out.txt" 2>"$WORK/err.txt" || rc=$?
[[ $rc -eq 2 ]] && grep -q "overlap the tuning seeds" "$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "overlapping seeds: exit $rc"; }
rc=0
"$S" calibrate --algorithm gradient --out "$WORK/bad" >"$WORK/out.txt" 2>"$WORK/err.txt" || rc=$?
[[ $rc -eq 2 ]] && grep -q "'gradient' is not one of" "$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "bad algorithm: exit $rc"; }
[[ ! -e $WORK/overlap && ! -e $WORK/bad ]] || shoal_fail "a refused calibration left a directory behind"
shoal_pass "a different search, overlapping seeds and an unknown algorithm are refused (exit 2)"
