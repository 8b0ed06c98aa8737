#!/usr/bin/env bash
# Bad scenario or parameter files make shoal-sim exit 2 with
# "file:line: field: reason"; bad options, and parameters whose R_s or V_max
# differ from the scenario's, exit 2 too.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/sim_lib.sh"
core_setup core_sim_bad_inputs

good=$SHOAL_SOURCE/deploy/scenarios/static.yaml
[[ -f $good ]] || shoal_fail "$good is missing"

# a small valid scenario; each case below breaks one line of it
write_scenario() {
  cat >"$WORK/$1.yaml" <<YAML
name: $1
arena: {width: 20, height: 10}
threats:
  - position: [2, 2]
robots:
  - id: 1
    position: [10, 5]
  - id: 2
    position: [12, 5]
YAML
}
write_scenario ok
"$SHOAL_BIN/shoal-sim" --scenario "$WORK/ok.yaml" --out "$WORK/ok-run" --quiet ||
  shoal_fail "the unbroken scenario does not run (exit $?)"

write_scenario unknown_key && echo "colour: red" >>"$WORK/unknown_key.yaml"
core_expect_exit2 "unknown key" "unknown_key\.yaml:10: colour: unknown key" --scenario "$WORK/unknown_key.yaml" --out "$WORK/r"

write_scenario wrong_type && sed -i 's/width: 20/width: wide/' "$WORK/wrong_type.yaml"
core_expect_exit2 "wrong type" "wrong_type\.yaml:2: arena\.width: must be a number" --scenario "$WORK/wrong_type.yaml" --out "$WORK/r"

write_scenario negative && sed -i 's/height: 10/height: -10/' "$WORK/negative.yaml"
core_expect_exit2 "negative size" "negative\.yaml:2: arena\.height: must be > 0" --scenario "$WORK/negative.yaml" --out "$WORK/r"

write_scenario outside && sed -i 's/\[12, 5\]/[25, 5]/' "$WORK/outside.yaml"
core_expect_exit2 "robot outside the arena" "outside\.yaml:9: robots\[1\]\.position: .*outside the arena" --scenario "$WORK/outside.yaml" --out "$WORK/r"

write_scenario duplicate && sed -i 's/id: 2/id: 1/' "$WORK/duplicate.yaml"
core_expect_exit2 "duplicate id" "duplicate\.yaml:8: robots\[1\]\.id: duplicate id 1" --scenario "$WORK/duplicate.yaml" --out "$WORK/r"

write_scenario in_obstacle && printf 'obstacles:\n  - circle: {center: [10, 5], radius: 1}\n' >>"$WORK/in_obstacle.yaml"
core_expect_exit2 "robot inside an obstacle" "in_obstacle\.yaml:7: robots\[0\]\.position: .*inside obstacle" --scenario "$WORK/in_obstacle.yaml" --out "$WORK/r"

write_scenario threat_outside && sed -i 's/\[2, 2\]/[2, 30]/' "$WORK/threat_outside.yaml"
core_expect_exit2 "threat outside the arena" "threat_outside\.yaml:4: threats\[0\]\.position: .*outside the arena" --scenario "$WORK/threat_outside.yaml" --out "$WORK/r"

write_scenario syntax && sed -i 's/\[10, 5\]/[10, 5/' "$WORK/syntax.yaml"
core_expect_exit2 "YAML syntax error" "syntax\.yaml:[0-9]+: \(syntax\)" --scenario "$WORK/syntax.yaml" --out "$WORK/r"

printf 'binn:\n  A: 15\n  Z: 1\n' >"$WORK/params_unknown.yaml"
core_expect_exit2 "unknown parameter" "params_unknown\.yaml:3: binn\.Z: unknown parameter" --scenario "$good" --params "$WORK/params_unknown.yaml" --out "$WORK/r"

printf 'binn:\n  beta: 1.5\n' >"$WORK/params_range.yaml"
core_expect_exit2 "parameter out of range" "params_range\.yaml:2: binn\.beta: 1\.5 is outside \[0, 1\]" --scenario "$good" --params "$WORK/params_range.yaml" --out "$WORK/r"

# The agent's R_s and V_max are the scenario's, or the run is refused.
printf 'sensing_range: 7\n' >"$WORK/params_short_sight.yaml"
core_expect_exit2 "R_s disagrees with the scenario" "sensing_range: 7 m in the agent's parameters, 8 m in the scenario" --scenario "$good" --params "$WORK/params_short_sight.yaml" --out "$WORK/r"
write_scenario fast && echo "max_speed: 2" >>"$WORK/fast.yaml"
core_expect_exit2 "V_max disagrees with the scenario" "max_speed: 1\.4 m/s in the agent's parameters, 2 m/s in the scenario" --scenario "$WORK/fast.yaml" --out "$WORK/r"

# An arena whose Escape-robot map would not fit (1500 x 1500 neurons at 1 m
# cells, over the 1e6 limit) is refused up front, not a std::bad_alloc later.
write_scenario vast && sed -i 's/width: 20, height: 10/width: 1500, height: 1500/' "$WORK/vast.yaml"
core_expect_exit2 "arena too large for the BINN map" \
  "vast\.yaml:2: arena: the arena \(1500 m x 1500 m\) needs 2250000 neurons .*binn\.cell_size 1\.5 m or more" \
  --scenario "$WORK/vast.yaml" --out "$WORK/r"
"$SHOAL_BIN/shoal-sim" --scenario "$WORK/vast.yaml" --out "$WORK/vast-coarse" --quiet --no-pictures \
  --set binn.cell_size=1.5 --set binn.r0=2.2 > /dev/null 2>&1 || shoal_fail "the vast arena with 1.5 m cells does not run"
rm -rf "$WORK/vast-coarse"

core_expect_exit2 "missing scenario file" "nonexistent" --scenario "$WORK/nonexistent.yaml" --out "$WORK/r"
core_expect_exit2 "unknown method" "--method: 'teleport'" --scenario "$good" --method teleport --out "$WORK/r"
core_expect_exit2 "missing --out" "out" --scenario "$good"
core_expect_exit2 "bad log level" "log-level" --scenario "$good" --out "$WORK/r" --log-level loud

[[ ! -e $WORK/r ]] || shoal_fail "a rejected run still wrote $WORK/r"
shoal_pass "no run directory was written for rejected inputs"
