#!/usr/bin/env bash
# shoal-study generalize: 2 families x 2 methods x 2 tuning cases make the
# report (Markdown, HTML, JSON) with one summary row per family and one
# result per family x method; runs-tuning.csv has a row per run; a second
# invocation redoes nothing and writes identical files; the evaluation seeds
# are a separate range (checked with --dry-run only: they are never run here);
# bad input exits with 2.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/study_lib.sh"
study_setup study_generalize_small
S=$SHOAL_BIN/shoal-study
D=$WORK/gen

"$S" generalize --help >"$WORK/help.txt" || shoal_fail "generalize --help exited with $?"
for opt in --seeds --cases --families --methods --jobs --out --dry-run; do
  grep -q -- "$opt" "$WORK/help.txt" || shoal_fail "generalize --help does not mention $opt"
done

generalize() {
  "$S" generalize --seeds tuning --cases 2 --families clutter,multi-threat --methods shoal,zhao --jobs 2 --out "$D" \
    >"$WORK/out.txt" 2>"$WORK/err.txt" || { cat "$WORK/err.txt" >&2; shoal_fail "shoal-study generalize exited with $?"; }
  tail -n 3 "$WORK/err.txt" >&2
}

generalize
grep -q "8 runs: executed 8, reused 0, errors 0" "$WORK/err.txt" || shoal_fail "the first invocation did not run all 8 runs"
study_csv_check "$D/runs-tuning.csv" 8
for c in clutter-100001 clutter-100002 multi-threat-100001 multi-threat-100002; do
  [[ -f $D/cases/$c.yaml ]] || shoal_fail "cases/$c.yaml missing"
  for m in shoal zhao; do
    [[ -f $D/runs/$c/$m/summary.json ]] || shoal_fail "runs/$c/$m/summary.json missing"
  done
done
shoal_pass "8 runs of seeds 100001-100002, one directory each"

md=$D/generalization-tuning.md
for f in "$md" "$D/generalization-tuning.html" "$D/generalization-tuning.json"; do
  [[ -s $f ]] || shoal_fail "$f is missing or empty"
done
grep -q "^# Generalization study: tuning seeds" "$md" || shoal_fail "the report's title does not name the tuning set"
grep -q "case seeds 100001–100002" "$md" || shoal_fail "the report does not give the seed range"
engine=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["engine"])' "$D/generalization-tuning.json")
[[ ${#engine} -eq 64 ]] || shoal_fail "the JSON's engine fingerprint is '$engine'"
grep -q "fingerprint \`$engine\`" "$md" || shoal_fail "the Markdown does not give the engine fingerprint"
sha=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["params_sha256"])' "$D/generalization-tuning.json")
grep -q "\"params_sha256\":\"$sha\"\|\"params_sha256\": \"$sha\"" "$D/runs/clutter-100001/shoal/summary.json" \
  || shoal_fail "the report's parameter SHA is not the runs' ($sha)"
grep -q "^| family | shoal | zhao |$" "$md" || shoal_fail "no summary table with a column per method"
for f in clutter:2 multi-threat:2 "all families:4"; do
  n=$(grep -c "^| ${f%:*} | [0-9]/${f##*:} ([0-9]*–[0-9]* %) | [0-9]/${f##*:} ([0-9]*–[0-9]* %) |$" "$md" || true)
  [[ $n -eq 1 ]] || shoal_fail "summary row for '${f%:*}': $n rows of the form s/${f##*:} (lo–hi %)"
done
for f in clutter multi-threat; do grep -q "^## $f$" "$md" || shoal_fail "no section for $f"; done
# the JSON: one result per family x method, successes as in runs-tuning.csv
python3 - "$D/generalization-tuning.json" "$D/runs-tuning.csv" <<'PY' || shoal_fail "the JSON does not match runs-tuning.csv"
import csv, json, sys
j = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert j["seed_set"] == "tuning" and j["first_seed"] == 100001 and j["cases_per_family"] == 2, j
got = {(r["family"], r["method"]): r for r in j["results"]}
assert sorted(got) == [(f, m) for f in ("clutter", "multi-threat") for m in ("shoal", "zhao")], sorted(got)
for (f, m), r in got.items():
    mine = [x for x in rows if x["family"] == f and x["method"] == m]
    ok = sum(x["success"] == "true" for x in mine)
    assert r["runs"] == len(mine) == 2 and r["successes"] == ok, (f, m, r["runs"], r["successes"], ok)
    assert 0 <= r["wilson95"][0] <= r["success_rate"] <= r["wilson95"][1] <= 1, r
    causes = sum(r["causes"].values())
    assert causes == 2 - ok == len(r["failed_cases"]), (f, m, r["causes"], r["failed_cases"])
PY
shoal_pass "report: header with seed set, engine and parameter SHA; a row per family, a result per family x method"

before=$(study_digest "$D")
generalize
grep -q "8 runs: executed 0, reused 8, errors 0" "$WORK/err.txt" || shoal_fail "the second invocation redid runs"
[[ $(study_digest "$D") == "$before" ]] || shoal_fail "files changed on the second invocation"
shoal_pass "second invocation: executed 0, reused 8, every file identical"

# the evaluation set: its own seeds, listed by --dry-run, which runs and writes nothing
"$S" generalize --seeds evaluation --cases 2 --families clutter --methods shoal --out "$WORK/eval" --dry-run \
  >"$WORK/plan.txt" 2>"$WORK/err.txt"
[[ $(cat "$WORK/plan.txt") == $'clutter-900001 shoal\nclutter-900002 shoal' ]] \
  || shoal_fail "the evaluation plan is not seeds 900001-900002: $(cat "$WORK/plan.txt")"
[[ ! -e $WORK/eval ]] || shoal_fail "--dry-run wrote $WORK/eval"
# the default method list is the agent library's
"$S" generalize --seeds tuning --cases 1 --families clutter --out "$WORK/x" --dry-run >"$WORK/plan.txt" 2>/dev/null
want=$("$SHOAL_BIN/shoal-sim" --help | sed -n 's/.*controller method: //p' | sed 's/ *([^)]*)//g' | tr -d ' ' | tr ',' '\n' |
  sed 's/^/clutter-100001 /')
[[ $(cat "$WORK/plan.txt") == "$want" ]] || shoal_fail "the default methods are not shoal-sim's: $(tr '\n' ' ' <"$WORK/plan.txt")"
shoal_pass "evaluation seeds 900001-... apart from the tuning ones; default methods = the library's"
# --first-case starts further into a set: seeds no earlier study ran
"$S" generalize --seeds evaluation --first-case 101 --cases 2 --families clutter --methods shoal --out "$WORK/eval" \
  --dry-run >"$WORK/plan.txt" 2>/dev/null
[[ $(cat "$WORK/plan.txt") == $'clutter-900101 shoal\nclutter-900102 shoal' ]] \
  || shoal_fail "--first-case 101 is not seeds 900101-900102: $(cat "$WORK/plan.txt")"
shoal_pass "--first-case 101: seeds 900101-900102"

expect2() {
  local what=$1; shift
  set +e
  "$S" generalize "$@" >/dev/null 2>"$WORK/bad.txt"
  local rc=$?
  set -e
  [[ $rc -eq 2 ]] || shoal_fail "$what: exit $rc, expected 2"
}
expect2 "no seed set" --cases 1 --out "$WORK/y"
expect2 "unknown seed set" --seeds everything --cases 1 --out "$WORK/y"
expect2 "unknown family" --seeds tuning --families nowhere --out "$WORK/y"
grep -q "family 'nowhere' is not one of" "$WORK/bad.txt" || shoal_fail "unknown family: no message naming it"
expect2 "unknown method" --seeds tuning --methods shoal,bogus --out "$WORK/y"
expect2 "bad --set" --seeds tuning --set binn.nothing=1 --out "$WORK/y"
expect2 "--first-case past the set" --seeds tuning --first-case 100000 --cases 2 --out "$WORK/y"
[[ ! -e $WORK/y ]] || shoal_fail "bad input wrote a study directory"
shoal_pass "bad input exits 2 and writes nothing"
