#!/usr/bin/env bash
# End-to-end tests over a real roscore: fake Turtlebots on builtin:empty_square at accelerated
# simulated time (/clock from the fakes), scanned by omtscan_ros with the `full` method.
#   test_ros_scan.sh MODE OMTSCAN NODE_BIN_DIR
# MODE scan:   3 robots scan until the scan ends on its own; no collisions, run.json written,
#              completeness within 5 points of `omtscan scan` with the same robots and seed.
# MODE fault:  tb1 stops publishing its pose after 30 s; it is stopped and left out of planning,
#              the other two finish the scan.
# MODE sigint: SIGINT to omtscan_ros mid-scan; it stops the robots and writes what it has
#              (run.interrupted.json, map.bt, reconstruction.ply), never run.json.
# MODE close:  3 robots start close together (robots.start_spread 0.4 m); the fakes are physical to
#              each other (they see each other's bodies and refuse moves into each other): 0 robot
#              contacts in the fakes and in run.json, discs never closer than two radii, and the
#              teammate filter removed the teammates the fakes' clouds show (lidar hits always;
#              depth pixels whenever a teammate stood squarely in a camera's view for 10 steps).
# Every mode: the fakes report 0 collisions and 0 robot contacts.
# Starts its own roscore on 127.0.0.1 (port 11400 + pid % 1000) with its own ROS_HOME and
# ROS_LOG_DIR, and stops every process it started, by PID, whatever happens.
set -euo pipefail
mode=$1 omtscan=$2 bin_dir=$3
pkg_path=$(cd "$bin_dir/../.." && pwd)
py=/usr/bin/python3
work=$(mktemp -d /tmp/omtscan-ros-$mode.XXXXXX)
port=$((11400 + $$ % 1000))
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/log ROS_PACKAGE_PATH=$pkg_path
unset ROS_NAMESPACE
mkdir -p "$ROS_HOME" "$ROS_LOG_DIR"

core_pid="" launch_pid="" core_children=() children=()
stop_pid() {  # SIGINT, then SIGTERM, then SIGKILL; by PID only
  local pid=$1 i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -INT "$pid" 2>/dev/null || true
  for i in $(seq 150); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.2; done
  kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq 25); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.2; done
  kill -KILL "$pid" 2>/dev/null || true
}
children_of() { pgrep -P "$1" 2>/dev/null || true; }  # to check at the end that they are gone
cleanup() {
  local status=$? left=()
  [ -n "$launch_pid" ] && stop_pid "$launch_pid"
  for c in "${children[@]}"; do kill -0 "$c" 2>/dev/null && { left+=("$c"); stop_pid "$c"; }; done
  [ -n "$core_pid" ] && stop_pid "$core_pid"
  for c in "${core_children[@]}"; do kill -0 "$c" 2>/dev/null && { left+=("$c"); stop_pid "$c"; }; done
  if [ ${#left[@]} -gt 0 ]; then echo "stopped leftover processes: ${left[*]}" >&2; status=1; fi
  if [ $status -eq 0 ]; then rm -rf "$work"; else echo "kept $work for inspection" >&2; fi
  exit $status
}
trap cleanup EXIT

roscore -p "$port" > "$work/roscore.log" 2>&1 &
core_pid=$!
for i in $(seq 150); do
  rosparam get /rosdistro > /dev/null 2>&1 && break
  kill -0 "$core_pid" 2>/dev/null || { cat "$work/roscore.log" >&2; echo "roscore died" >&2; exit 1; }
  sleep 0.2
done
rosparam get /rosdistro > /dev/null || { echo "no master on port $port" >&2; exit 1; }
core_children=($(children_of "$core_pid"))

robots=3 seed=1 extra=()
case $mode in
  scan) ;;
  fault) extra=(fault_robot:=1 fault_after:=30) ;;
  sigint) robots=2 seed=2 ;;
  close) extra=(overrides:=robots.start_spread=0.4) ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac

if [ "$mode" = scan ]; then  # the same scan in the simulator, for comparison
  "$omtscan" scan --scene builtin:empty_square --method full --robots $robots --seed $seed --out "$work/sim" \
    > "$work/sim.log" 2>&1
fi

roslaunch omtscan_turtlebot sim.launch robots:=$robots seed:=$seed out:="$work/ros" report_dir:="$work" \
  "${extra[@]}" > "$work/launch.log" 2>&1 &
launch_pid=$!
started=$(date +%s)
for i in $(seq 100); do  # remember the node processes once they are up
  [ "$(pgrep -P "$launch_pid" | wc -l)" -ge $((robots + 1)) ] && break
  sleep 0.2
done
children=($(children_of "$launch_pid"))
echo "roscore $core_pid (${core_children[*]}), roslaunch $launch_pid, nodes ${children[*]}"

if [ "$mode" = sigint ]; then
  for i in $(seq 600); do grep -q "interval   3 " "$work/launch.log" && break; sleep 0.2; done
  node_pid=$(rosnode info /omtscan_ros 2>/dev/null | sed -n 's/^Pid: //p')
  [ -n "$node_pid" ] || { echo "omtscan_ros not found" >&2; exit 1; }
  echo "SIGINT to omtscan_ros ($node_pid) after interval 3"
  kill -INT "$node_pid"
fi

while kill -0 "$launch_pid" 2>/dev/null; do  # omtscan_ros is required: its end ends the launch
  if [ $(($(date +%s) - started)) -gt 240 ]; then
    tail -n 30 "$work/launch.log" >&2; echo "the scan did not end within 240 s" >&2; exit 1
  fi
  sleep 1
done
wait "$launch_pid" || true
launch_pid=""
echo "roslaunch ended after $(($(date +%s) - started)) s"
grep -E "interval +[0-9]+ \||omtscan_ros: |fake tb[0-9]: [0-9]+ collisions" "$work/launch.log" | sed 's/\x1b\[[0-9;]*m//g' || true

"$py" - "$mode" "$work" "$robots" <<'PY'
import glob, json, math, os, re, sys
mode, work, robots = sys.argv[1], sys.argv[2], int(sys.argv[3])
out = os.path.join(work, "ros")
def fail(msg):
    print("FAIL:", msg, file=sys.stderr)
    sys.exit(1)
fakes = {}
for f in sorted(glob.glob(os.path.join(work, "fake_tb*.json"))):
    j = json.load(open(f))
    fakes[j["robot"]] = j
if len(fakes) != robots:
    fail(f"{len(fakes)} fake reports for {robots} robots")
for name, j in fakes.items():
    if j["collisions"] != 0:
        fail(f"{name} collided {j['collisions']} times")
    if j["robot_contacts"] != 0:
        fail(f"{name} ran into a teammate {j['robot_contacts']} times")
    if j["range_scans"] == 0:
        fail(f"{name} published no range sweep")
    print(f"{name}: {j['odometer_m']:.1f} m driven, {j['clouds']} clouds, {j['range_scans']} range sweeps, "
          f"0 collisions, 0 robot contacts")
# omtscan_ros's closing counters: every robot's range sweeps reached the loop.
log = re.sub(r"\x1b\[[0-9;]*m", "", open(os.path.join(work, "launch.log")).read())
used = {n: int(k) for n, k in re.findall(r"omtscan_ros: (tb[0-9]+): .*range scans ([0-9]+) ", log)}
if sorted(used) != sorted(fakes) or min(used.values()) == 0:
    fail(f"range scans taken in by omtscan_ros: {used}")
for f in ("map.bt", "reconstruction.ply", "paths.csv"):
    if not os.path.getsize(os.path.join(out, f)):
        fail(f"{f} is empty")

if mode == "sigint":
    if os.path.exists(os.path.join(out, "run.json")):
        fail("an interrupted scan wrote run.json")
    r = json.load(open(os.path.join(out, "run.interrupted.json")))
    if r["status"] != "interrupted" or r["termination"]["reason"] != "stopped":
        fail(f"status {r['status']}, termination {r['termination']}")
    print(f"interrupted after {len(r['intervals'])} intervals, {r['metrics']['frames']} frames: "
          f"run.interrupted.json, map.bt, reconstruction.ply written")
    sys.exit(0)

r = json.load(open(os.path.join(out, "run.json")))
m = r["metrics"]
if r["termination"]["reason"] != "no task above threshold":
    fail(f"termination: {r['termination']}")
if m["collisions"] != 0:
    fail(f"{m['collisions']} collisions in run.json")
# Closest approach of two robots (paths.csv has every robot at each step).
rows = [l.split(",") for l in open(os.path.join(out, "paths.csv")).read().split("\n")[1:] if l]
by_t = {}
for t, rb, x, y, _ in rows:
    by_t.setdefault(t, {})[int(rb)] = (float(x), float(y))
closest = min((math.dist(a, b) for ps in by_t.values() for i, a in ps.items() for k, b in ps.items() if i < k),
              default=float("inf"))
print(f"ROS: completeness {m['completeness_pct']:.1f} %, {m['energy_m']:.1f} m, {m['frames']} frames, "
      f"{m['intervals']} intervals, {m['sim_time_s']:.0f} s simulated, closest robots {closest:.2f} m apart, "
      f"{m['robot_contacts']} robot contacts, {m['coordination_wait_s']:.1f} robot-s waiting "
      f"({m['safety_hold_s']:.1f} s held), {m['deadlocks_resolved']} deadlocks, "
      f"{m['teammate_pixels_dropped']} teammate pixels and {m['teammate_hits_dropped']} lidar hits dropped")
if m["robot_contacts"] != 0:
    fail(f"{m['robot_contacts']} robot contacts in run.json")
radius = float(re.search(r"^robots:\n(?:  .*\n)*?  radius: ([0-9.]+)", r["config"], re.M).group(1))
if robots > 1 and closest < 2 * radius - 0.02:  # paths.csv has every robot at each step
    fail(f"two robots {closest:.2f} m apart: their discs ({radius} m) overlapped")

if mode == "scan":
    s = json.load(open(os.path.join(work, "sim", "run.json")))["metrics"]
    d = m["completeness_pct"] - s["completeness_pct"]
    print(f"simulator: completeness {s['completeness_pct']:.1f} %, {s['energy_m']:.1f} m, {s['frames']} frames, "
          f"{s['intervals']} intervals; difference {d:+.1f} points")
    if abs(d) > 5.0:
        fail(f"completeness differs by {d:+.1f} points from the simulator")
elif mode == "close":
    starts = [f["start"][:2] for f in fakes.values()]
    gap = min(math.dist(a, b) for i, a in enumerate(starts) for b in starts[i + 1:])
    print(f"starts at most {gap:.2f} m apart")
    if gap > 1.0:
        fail(f"the robots did not start close together ({gap:.2f} m)")
    # Whether a teammate stood squarely in a camera's view (0.8-2.5 m ahead, within 0.4 rad of
    # its axis: well inside the depth range and the field of view) is up to the run's timing;
    # starting 0.45 m apart they are too close for the depth camera, and some runs spread out
    # looking away from each other. The lidar sees them whatever the heading.
    poses = {}
    for t, rb, x, y, yaw in rows:
        poses.setdefault(t, {})[int(rb)] = (float(x), float(y), float(yaw))
    in_view = 0
    for ps in poses.values():
        for i, (x, y, yaw) in ps.items():
            for k, (u, v, _) in ps.items():
                off = (math.atan2(v - y, u - x) - yaw + math.pi) % (2 * math.pi) - math.pi
                in_view += i != k and 0.8 <= math.dist((x, y), (u, v)) <= 2.5 and abs(off) < 0.4
    print(f"a teammate squarely in a camera's view at {in_view} robot-steps")
    if m["teammate_hits_dropped"] == 0:
        fail("the teammate filter dropped no lidar hit: the fakes' sweeps showed no teammate?")
    if in_view >= 10 and m["teammate_pixels_dropped"] == 0:
        fail("the teammate filter dropped no depth pixel though a teammate stood in view")
elif mode == "fault":
    stale = [e for e in r["events"] if e["kind"] == "stale" and e["robot"] == 1]
    if not stale:
        fail("no stale event for tb1")
    t_stale = stale[0]["t"]
    after = [i for i in r["intervals"] if i["t_start"] > t_stale]
    if not after:
        fail("no interval after tb1 went stale")
    for i in after:
        if i["tasks_per_robot"][1] != 0 or i["active_robots"] != robots - 1:
            fail(f"interval {i['index']} still planned with tb1: {i['tasks_per_robot']}")
    if sum(i["assigned"] for i in after) == 0:
        fail("nobody scanned after tb1 dropped out")
    f1 = fakes["tb1"]
    moved = math.dist(f1["end"][:2], f1["pose_at_fault"][:2])
    if moved > 0.5:
        fail(f"tb1 drove {moved:.2f} m after its pose went stale")
    print(f"tb1 stale at t = {t_stale:.1f} s ({stale[0]['what']}); {len(after)} intervals after it with "
          f"{robots - 1} robots; tb1 moved {moved:.2f} m after its pose stopped")
PY
echo "PASS: $mode"
