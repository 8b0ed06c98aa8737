#!/usr/bin/env bash
# replay.html in headless Debian Chromium: load it with #autotest (the page plays
# itself, scrubs, toggles its controls and writes a self-check into the DOM),
# take a screenshot, and FAIL on any JavaScript error, a blank canvas or a blank
# screenshot. The charts under the arena (robots per mode, alpha_A, distance to
# the nearest threat with the danger radius, hierarchy index) must exist, their
# cursors must follow the slider, and what they plot at sampled times, with the
# hierarchy edges drawn on the arena, must equal what check_replay_charts.py
# computes from the run's CSV files. Negative controls (an injected error, a
# canvas that draws nothing, a uniform PNG, changed chart data, a slider whose
# input never reaches the page) prove that each check can fail.
#
# Run source: $SHOAL_VIZ_RUN_DIR if set (e.g. a shoal-sim run directory), else a
# scripted fixture run written by shoal-plot-fixture.
# Exit 77 (CTest SKIP) when chromium is not installed.
set -euo pipefail
: "${SHOAL_BIN:?SHOAL_BIN must point at the bin directory of the build}"

chromium_bin=${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if [[ -z "$chromium_bin" ]]; then
  echo "SKIP: chromium not installed (apt-get install chromium)"
  exit 77
fi

work=$(mktemp -d /tmp/shoal-viz-replay.XXXXXX)
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do
    kill -TERM "$pid" 2>/dev/null || true
  done
  # Chromium's helpers carry our unique profile path; stop any that outlived the browser, by PID.
  local left
  left=$(pgrep -f -- "--user-data-dir=$work/profile" || true)
  if [[ -n "$left" ]]; then
    echo "cleanup: stopping leftover chromium processes: $left" >&2
    kill -KILL $left 2>/dev/null || true
    status=1
  fi
  if [[ "${SHOAL_VIZ_KEEP:-0}" == 1 || $status -ne 0 ]]; then
    echo "artifacts kept in $work" >&2
  else
    rm -rf "$work"
  fi
  exit $status
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)

# One headless Chromium run; "$1" = output mode (--dump-dom or --screenshot=FILE), "$2" = URL.
# Writes stdout to $work/out.txt and stderr to $work/err.txt.
run_chromium() {
  local mode=$1 url=$2 profile="$work/profile"
  rm -rf "$profile"
  mkdir -p "$profile"
  timeout --kill-after=10 120 "$chromium_bin" --headless --no-sandbox --disable-gpu \
    --disable-background-networking --disable-component-update --disable-sync --no-first-run \
    --disable-extensions --user-data-dir="$profile" --window-size=1280,900 --hide-scrollbars \
    --enable-logging=stderr --v=0 --virtual-time-budget=30000 "$mode" "$url" \
    >"$work/out.txt" 2>"$work/err.txt" &
  local pid=$!
  pids+=("$pid")
  local rc=0
  wait "$pid" || rc=$?
  pids=()
  return $rc
}

# The self-check JSON the page wrote into <pre id="autotest-result">, or "" if none.
autotest_result() {
  python3 - "$work/out.txt" <<'PY'
import html, re, sys
dom = open(sys.argv[1], encoding="utf-8", errors="replace").read()
m = re.search(r'<pre id="autotest-result"[^>]*>(.*?)</pre>', dom, re.S)
print(html.unescape(m.group(1)).strip() if m else "")
PY
}

json_field() {  # json_field JSON EXPR
  python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(eval(sys.argv[2], {}, {"d": d}))' "$1" "$2"
}

# PNG statistics with the standard library only: the region (x y w h) of a PNG,
# its luminance variance, distinct colours and pixels near each mode colour.
png_check() {  # png_check FILE X Y W H  -> prints JSON
  python3 - "$@" <<'PY'
import json, struct, sys, zlib
path, x0, y0, w0, h0 = sys.argv[1], *map(int, sys.argv[2:6])
data = open(path, "rb").read()
if data[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit("not a PNG: " + path)
pos, idat, width = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
if depth != 8 or ctype not in (2, 6) or interlace:
    sys.exit(f"unsupported PNG (depth {depth}, colour type {ctype}, interlace {interlace})")
bpp = 3 if ctype == 2 else 4
raw, stride = zlib.decompress(idat), width * bpp
rows, prev, i = [], bytearray(stride), 0
for _ in range(height):
    f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride]); i += 1 + stride
    for k in range(stride):
        a = line[k - bpp] if k >= bpp else 0
        b = prev[k]; c = prev[k - bpp] if k >= bpp else 0
        if f == 1: line[k] = (line[k] + a) & 255
        elif f == 2: line[k] = (line[k] + b) & 255
        elif f == 3: line[k] = (line[k] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[k] = (line[k] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
x1, y1 = min(width, x0 + w0), min(height, y0 + h0)
modes = {"align": (0xe8, 0xb8, 0x00), "escape": (0xd6, 0x27, 0x28), "follow": (0x1f, 0x5f, 0xbf)}
near = {k: 0 for k in modes}
n = s = s2 = 0
colours = set()
for y in range(max(0, y0), y1):
    line = rows[y]
    for x in range(max(0, x0), x1):
        r, g, b = line[x * bpp], line[x * bpp + 1], line[x * bpp + 2]
        lum = 0.299 * r + 0.587 * g + 0.114 * b
        n += 1; s += lum; s2 += lum * lum
        if len(colours) < 5000: colours.add((r >> 3, g >> 3, b >> 3))
        for k, (mr, mg, mb) in modes.items():
            if abs(r - mr) < 12 and abs(g - mg) < 12 and abs(b - mb) < 12: near[k] += 1
mean = s / n if n else 0.0
print(json.dumps({"width": width, "height": height, "pixels": n,
                  "variance": (s2 / n - mean * mean) if n else 0.0,
                  "distinct": len(colours), "mode_pixels": near}))
PY
}

# A PNG is "drawn" when the region varies, has many colours and shows a robot colour.
png_is_drawn() {  # png_is_drawn STATS_JSON
  json_field "$1" 'd["pixels"] > 10000 and d["variance"] > 100 and d["distinct"] > 50 and max(d["mode_pixels"].values()) >= 20'
}

# ---------------------------------------------------------------- the run
run_dir=${SHOAL_VIZ_RUN_DIR:-}
if [[ -z "$run_dir" ]]; then
  run_dir="$work/run"
  "$SHOAL_BIN/shoal-plot-fixture" "$run_dir" --log-level warn || fail "shoal-plot-fixture failed"
fi
"$SHOAL_BIN/shoal-plot" "$run_dir" --at 0,8,16,26,40,60 --out "$work/trajectory.svg" --replay "$work/replay.html" \
  --png --log-level warn || fail "shoal-plot failed"
page="$work/replay.html"
[[ -s "$page" ]] || fail "no replay.html"

# Self-contained: no external resources of any kind.
if grep -Eio '(src|href)[[:space:]]*=[[:space:]]*"[^"#][^"]*"|https?://|@import|url\(' "$page" | head -5 | grep .; then
  fail "replay.html references something outside itself"
fi

# The trajectory figure: well-formed SVG and a PNG that is not blank.
if command -v xmllint >/dev/null; then
  xmllint --noout "$work/trajectory.svg" || fail "trajectory.svg is not well-formed XML"
fi
if command -v rsvg-convert >/dev/null; then
  [[ -s "$work/trajectory.png" ]] || fail "shoal-plot --png wrote no PNG although rsvg-convert is installed"
  read -r pw ph < <(python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print(*struct.unpack(">II", d[16:24]))' "$work/trajectory.png")
  figure_stats=$(png_check "$work/trajectory.png" 0 0 "$pw" "$ph")
  echo "trajectory.png: $figure_stats"
  [[ $(png_is_drawn "$figure_stats") == True ]] || fail "trajectory.png looks blank"
fi

# ---------------------------------------------------------------- the replay, played
run_chromium --dump-dom "file://$page#autotest" || fail "chromium --dump-dom exited with $? (stderr in $work/err.txt)"
result=$(autotest_result)
echo "autotest: $result"
[[ -n "$result" ]] || fail "the page wrote no autotest result (did its script run?)"
[[ $(json_field "$result" 'd["ok"]') == True ]] || fail "autotest problems: $(json_field "$result" 'd.get("problems")') errors: $(json_field "$result" 'd.get("errors")')"
[[ $(json_field "$result" 'len(d["errors"])') == 0 ]] || fail "JavaScript errors: $(json_field "$result" 'd["errors"]')"
[[ $(json_field "$result" 'd["play_advanced"]') == True ]] || fail "playing did not advance the time"
[[ $(json_field "$result" '[c["name"] for c in d["charts"]]') == "['modes', 'alpha', 'distance', 'hierarchy']" ]] ||
  fail "the charts under the arena are not all there: $(json_field "$result" '[c["name"] for c in d["charts"]]')"
[[ $(json_field "$result" 'sum(d["charts"][0]["mode_pixels"]) > 0') == True ]] || fail "the chart of robots per mode shows no mode colour"
printf '%s' "$result" >"$work/autotest.json"
python3 "$here/check_replay_charts.py" "$work/autotest.json" "$run_dir" ||
  fail "the charts do not match the run directory (or do not follow the slider)"
if grep -q 'CONSOLE.*Uncaught' "$work/err.txt"; then
  grep 'CONSOLE.*Uncaught' "$work/err.txt" >&2
  fail "uncaught JavaScript error in the console"
fi
read -r cx cy cw ch < <(json_field "$result" '" ".join(str(round(v)) for v in d["canvas_rect"])')

run_chromium "--screenshot=$work/replay.png" "file://$page#autotest" || fail "chromium --screenshot exited with $?"
[[ -s "$work/replay.png" ]] || fail "no screenshot written"
shot_stats=$(png_check "$work/replay.png" "$cx" "$cy" "$cw" "$ch")
echo "screenshot canvas region: $shot_stats"
[[ $(png_is_drawn "$shot_stats") == True ]] || fail "the canvas in the screenshot looks blank"
if grep -q 'CONSOLE.*Uncaught' "$work/err.txt"; then fail "uncaught JavaScript error during the screenshot run"; fi
if [[ -n "${SHOAL_VIZ_SCREENSHOT:-}" ]]; then
  cp "$work/replay.png" "$SHOAL_VIZ_SCREENSHOT"
  echo "screenshot copied to $SHOAL_VIZ_SCREENSHOT"
fi

# ---------------------------------------------------------------- negative controls
# (a) a JavaScript error must be caught and reported.
python3 - "$page" "$work/broken_js.html" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
inject = '<script>setTimeout(function () { throw new Error("viz negative control"); }, 5);</script>'
open(sys.argv[2], "w", encoding="utf-8").write(page.replace("<head>", "<head>" + inject, 1))
PY
run_chromium --dump-dom "file://$work/broken_js.html#autotest" || true
bad=$(autotest_result)
[[ -n "$bad" && $(json_field "$bad" 'd["ok"]') == False ]] || fail "negative control: an injected error was not reported ($bad)"
grep -q 'viz negative control' <<<"$bad" || fail "negative control: the injected error message is missing ($bad)"
grep -q 'CONSOLE.*Uncaught.*viz negative control' "$work/err.txt" || fail "negative control: console check did not see the error"

# (b) a canvas that draws nothing must be reported blank.
python3 - "$page" "$work/blank.html" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
inject = ("<script>['fill','stroke','fillRect','strokeRect','fillText','strokeText','drawImage','putImageData']"
          ".forEach(function (m) { CanvasRenderingContext2D.prototype[m] = function () {}; });</script>")
open(sys.argv[2], "w", encoding="utf-8").write(page.replace("</head>", inject + "</head>", 1))
PY
run_chromium --dump-dom "file://$work/blank.html#autotest" || true
blank=$(autotest_result)
[[ -n "$blank" && $(json_field "$blank" 'd["ok"]') == False ]] || fail "negative control: a blank canvas passed ($blank)"
grep -q 'canvas is blank' <<<"$blank" || fail "negative control: blank canvas not named as such ($blank)"
grep -q 'chart not drawn: alpha' <<<"$blank" || fail "negative control: a chart that draws nothing passed ($blank)"

# (c) charts that plot other values than the run's must fail the comparison with the CSV:
# robot 1's alpha_A +0.01, robot 2's hierarchy index +1, robot 3 moved 3 m in x, in the page's data only.
python3 - "$page" "$work/changed.html" <<'PY'
import json, re, sys
page = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r'(<script id="shoal-run-data" type="application/json">)(.*?)(</script>)', page, re.S)
data = json.loads(m.group(2))
shift = lambda values, by: [None if v is None else v + by for v in values]
data["robots"][0]["a"] = shift(data["robots"][0]["a"], 10)
data["robots"][1]["k"] = shift(data["robots"][1]["k"], 1)
data["robots"][2]["x"] = shift(data["robots"][2]["x"], 3000)
text = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
open(sys.argv[2], "w", encoding="utf-8").write(page[:m.start(2)] + text + page[m.end(2):])
PY
run_chromium --dump-dom "file://$work/changed.html#autotest" || true
autotest_result >"$work/changed.json"
if python3 "$here/check_replay_charts.py" "$work/changed.json" "$run_dir" >"$work/changed.log" 2>&1; then
  fail "negative control: charts of changed data matched the CSV"
fi
for what in 'alpha_A plotted' 'hierarchy index plotted' 'distance to the nearest threat plotted'; do
  grep -q "$what" "$work/changed.log" || { cat "$work/changed.log" >&2; fail "negative control: a changed value was not caught ($what)"; }
done

# (d) a slider whose input events never reach the page: the cursors stay put and must fail.
python3 - "$page" "$work/stuck.html" <<'PY'
import sys
page = open(sys.argv[1], encoding="utf-8").read()
inject = ("<script>window.addEventListener('input', function (e) {"
          " if (e.target && e.target.id === 'scrub') e.stopImmediatePropagation(); }, true);</script>")
open(sys.argv[2], "w", encoding="utf-8").write(page.replace("<head>", "<head>" + inject, 1))
PY
run_chromium --dump-dom "file://$work/stuck.html#autotest" || true
autotest_result >"$work/stuck.json"
if python3 "$here/check_replay_charts.py" "$work/stuck.json" "$run_dir" >"$work/stuck.log" 2>&1; then
  fail "negative control: cursors that do not follow the slider passed"
fi
grep -q 'cursor of chart' "$work/stuck.log" || { cat "$work/stuck.log" >&2; fail "negative control: the stuck cursor was not named"; }

# (e) the PNG check must reject a uniform image.
python3 - "$work/uniform.png" <<'PY'
import struct, sys, zlib
w, h = 320, 200
raw = b"".join(b"\x00" + b"\xf4\xf4\xf0" * w for _ in range(h))
def chunk(kind, body): return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
[[ $(png_is_drawn "$(png_check "$work/uniform.png" 0 0 320 200)") == False ]] || fail "negative control: a uniform PNG passed"

echo "PASS: replay played in $("$chromium_bin" --version 2>/dev/null | head -1), no JS errors, canvas and screenshot drawn, charts follow the slider and equal the CSV; negative controls failed as they must"
