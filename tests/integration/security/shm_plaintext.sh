#!/usr/bin/env bash
# No plaintext sensor payload is found in /dev/shm during a secure run. The test scenario puts a
# small box with a marker corner in the robots' sensing range; the whole box is in range, so every
# SensorView carries its boundary as segments and one of them starts at the marker corner (x0, y0 as
# CDR doubles: a byte pattern only a SensorView holds; the corner is exact in binary, so the world's
# box outline reproduces it bit for bit). A scanner reads every Fast DDS
# shared-memory file created during the run, over and over, while the run goes on (real time,
# 4 s). The control: in the same run without DDS-Security the scanner finds the pattern, so a
# leak would be seen. With DDS-Security not even the marker's first double may appear.
TEST_NAME=security_shm_plaintext
source "$(dirname "$0")/common.sh"
require_secure_runtime
command -v python3 >/dev/null || fail "python3 is required for the /dev/shm scanner"

creds=$WORK/creds
make_credentials 3 "$creds"
# Marker coordinates unique to this run (never in another test's memory), in [24, 25) so the whole
# box lies within R_s of robot 2, and multiples of 2^-20 so
# that the box's centre +- half its size gives the corner back exactly.
mx=$(awk -v a=$((RANDOM * 32 + RANDOM % 32)) 'BEGIN{printf "%.17g", 24 + a / 1048576}')
my=$(awk -v a=$((RANDOM * 32 + RANDOM % 32)) 'BEGIN{printf "%.17g", 24 + a / 1048576}')
mx2=$(awk -v x="$mx" 'BEGIN{printf "%.17g", x + 0.5}')
my2=$(awk -v y="$my" 'BEGIN{printf "%.17g", y + 0.5}')
mr=0
cat >"$WORK/shm.yaml" <<EOF
# Three robots in range of one marked box; the threat only appears at the end.
name: shm-marker
seed: 1
arena: {width: 70, height: 70}
dt: 0.1
t_max: 4
safe_distance: 40
sensing_range: 8
robot_radius: 0.2
max_speed: 1.4
threats:
  - {position: [65, 65], appear_at: 4}
robots:
  - {id: 1, position: [20, 20]}
  - {id: 2, position: [23, 20]}
  - {id: 3, position: [20, 23]}
obstacles:
  - box: {min: [$mx, $my], max: [$mx2, $my2]}
EOF

cat >"$WORK/scan.py" <<'EOF'
# scan.py X Y R STOPFILE SINCE: scan /dev/shm/fastrtps_* files changed since SINCE until STOPFILE
# exists; print how often each pattern was seen, as JSON.
import glob, json, os, struct, sys, time
x, y, r = (float(v) for v in sys.argv[1:4])
stop, since = sys.argv[4], float(sys.argv[5])
patterns = {
    # a SensedObstacle segment from the marker corner: x0, y0
    "sensor_view_obstacle": struct.pack("<dd", x, y),
    "marker_x_double": struct.pack("<d", x),
}
seen = {k: 0 for k in patterns}
files, scans, scanned = set(), 0, 0
while True:
    last = os.path.exists(stop)
    for f in glob.glob("/dev/shm/fastrtps_*"):
        try:
            if os.stat(f).st_ctime < since:
                continue
            with open(f, "rb") as fh:
                data = fh.read()
        except OSError:
            continue  # a segment removed while we looked
        files.add(f)
        scanned += len(data)
        for k, p in patterns.items():
            if p in data:
                seen[k] += 1
    scans += 1
    if last:
        break
    time.sleep(0.05)
print(json.dumps({"scans": scans, "files": len(files), "bytes_scanned": scanned, "seen": seen}))
EOF

# scanned_run NAME ARGS...: a real-time run of the marker scenario with the scanner alongside.
scanned_run() {
  local name=$1 since scanner
  shift
  since=$(date +%s.%N)
  sleep 0.01
  rm -f "$WORK/$name.stop"
  python3 "$WORK/scan.py" "$mx" "$my" "$mr" "$WORK/$name.stop" "$since" >"$WORK/$name-scan.json" 2>"$WORK/$name-scan.err" &
  scanner=$!
  BG_PIDS+=("$scanner")
  launch "$name" "$WORK/shm.yaml" --realtime "$@"
  touch "$WORK/$name.stop"
  wait "$scanner" || fail "the /dev/shm scanner failed: $(cat "$WORK/$name-scan.err")"
}

scanned_run plain
expect "$WORK/plain-scan.json" '.files > 0 and .scans >= 10' "plain run: the scanner read the run's shared-memory files"
expect "$WORK/plain-scan.json" '.seen.sensor_view_obstacle > 0' \
  "control: without DDS-Security the SensorView marker is readable in /dev/shm"

# Secure runs keep off shared memory by default (UDPv4 only): ask for it, to see that what it
# carries is encrypted.
scanned_run secure --secure "$creds" --transport shm
expect "$WORK/secure/summary.json" '.complete == true' "secure real-time run complete"
expect "$WORK/secure-scan.json" '.files > 0 and .scans >= 10 and .bytes_scanned > 0' \
  "secure run: the scanner read the run's shared-memory files"
expect "$WORK/secure-scan.json" '.seen.sensor_view_obstacle == 0 and .seen.marker_x_double == 0' \
  "secure run: no SensorView marker, not even its first double, in /dev/shm"
