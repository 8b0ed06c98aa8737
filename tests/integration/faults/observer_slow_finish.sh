#!/usr/bin/env bash
# An observer that is still writing a run's files when the world has ended
# (summary.json written, the pictures of a long run still being drawn) is not
# stuck: launch-local.sh waits for it beyond its usual 30 s, and the files it
# was asked to write are kept. The observer here is the real one followed by
# 40 s of "drawing" (a wrapper), which the launcher's 30 s grace alone would
# cut short with SIGTERM. Control: the marker the wrapper writes when it is
# done exists only if the launcher let it finish.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-observer-slow-finish)
bin=$dir/bin
mkdir -p "$bin"
ln -s "$SHOAL_BIN/shoal-world" "$bin/shoal-world"
ln -s "$SHOAL_BIN/shoal-agent" "$bin/shoal-agent"
cat > "$bin/shoal-observer" <<WRAP
#!/usr/bin/env bash
"$SHOAL_BIN/shoal-observer" "\$@"; rc=\$?
case " \$* " in
  *" --print-summary "*) ;;
  *) sleep 40; echo done > "$dir/drawn" ;;
esac
exit \$rc
WRAP
chmod +x "$bin/shoal-observer"

run=$dir/run
began=$SECONDS
"$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" --bin "$bin" --domain "$domain" \
  --out "$run" > "$dir/launch.log" 2>&1
rc=$?
took=$((SECONDS - began))
((rc == 0)) || { tail -20 "$dir/launch.log" >&2; shoal_fail "launch-local.sh exited $rc"; }
[[ -f $dir/drawn ]] || shoal_fail "the observer was stopped before it finished (no marker)"
grep -q "observer still writing the run's files" "$dir/launch.log" || shoal_fail "the launcher did not say it waits for the observer"
grep -q 'SIGTERM' "$dir/launch.log" && shoal_fail "the launcher sent SIGTERM: $(grep SIGTERM "$dir/launch.log")"
jq -e '.complete == true' "$run/summary.json" > /dev/null || shoal_fail "summary.json is not complete"
shoal_assert_no_leftovers "$domain"
shoal_pass "an observer finishing 40 s after the world was waited for (launch took $took s, no SIGTERM)"
