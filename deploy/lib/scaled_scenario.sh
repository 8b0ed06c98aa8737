# The moving scenario scaled to N robots, as the deploy scripts generate it (bench.sh,
# soak.sh, scaleout.sh): its threat and a moving obstacle, N robots placed at random (about
# 20 m^2 per robot, as the paper's 13) in an arena grown to hold them. Source it; it defines
# one function and needs python3.
#
#   scaled_scenario N T_MAX FILE [--name NAME] [--end-after-escape S] [--no-obstacle] [--about TEXT]
#
#   T_MAX                 simulated seconds, a decimal number (written as Python's {:g} does)
#   --name NAME           the scenario's name (default scaled-N)
#   --end-after-escape S  seconds the run goes on once every robot has escaped (default 10;
#                         100000: no early end, the run lasts T_MAX)
#   --no-obstacle         leave the moving obstacle out: the threat and the robots only
#   --about TEXT          the file's first line, a comment, reads "# deploy/SCRIPT: TEXT", SCRIPT
#                         being the script that called (default "the moving scenario scaled to
#                         N robots")

scaled_scenario() {
  local n=$1 t_max=$2 file=$3 name="scaled-$1" end_after_escape=10 obstacle=1
  local about="the moving scenario scaled to $1 robots"
  shift 3
  while (($#)); do
    case $1 in
      --name) name=${2:?--name needs a name}; shift ;;
      --end-after-escape) end_after_escape=${2:?--end-after-escape needs seconds}; shift ;;
      --no-obstacle) obstacle=0 ;;
      --about) about=${2:?--about needs a text}; shift ;;
      *) echo "scaled_scenario: unknown option $1" >&2; return 2 ;;
    esac
    shift
  done
  python3 - "$n" "$t_max" "$name" "$end_after_escape" "$obstacle" \
    "deploy/$(basename "${BASH_SOURCE[1]}"): $about" > "$file" <<'EOF'
import math, sys
n, t_max, name, end_after_escape = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
obstacle, comment = sys.argv[5] == "1", sys.argv[6]
side = math.sqrt(20.0 * n)                       # about 20 m^2 per robot, as the paper's 13
w = max(70.0, math.ceil(18 + side + 40))
text = f"""# {comment}
name: {name}
seed: 1
arena: {{width: {w:g}, height: {w:g}}}
dt: 0.1
t_max: {t_max:g}
end_after_escape: {end_after_escape}
safe_distance: 20
sensing_range: 8
robot_radius: 0.2
max_speed: 1.4
threats:
  - {{position: [15, 15], appear_at: 0}}
robots:
  random: {{count: {n}, region: {{min: [18, 18], max: [{18 + side:.1f}, {18 + side:.1f}]}}, min_spacing: 1.5}}
"""
if obstacle:
    text += f"""obstacles:
  - box: {{min: [{w * 0.75:.1f}, {18 + side * 0.8:.1f}], max: [{w * 0.75 + 3:.1f}, {18 + side * 0.8 + 3:.1f}]}}
    velocity: [-0.5, 0]
"""
print(text)
EOF
}
