#!/usr/bin/env bash
# `slipsim collect` on the robot through the bridge (here `slipsim serve --lock-step` of Training A),
# its labels from a recorded angle stream (a CSV): one demonstration with the stream's angles
# beside its tactile frames; a malformed stream is one line naming the file and its line, exit 2.
# Usage: bridge_collect_test.sh SLIPSIM SOURCE_DIR
set -u
SLIPSIM=$1 SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
source "$(dirname "$0")/bridge_test_lib.sh"
scene=$SRC/scenes/stop/stop_train_a.yaml
# the recorded stream: still until 1.5 s of the robot's clock, then 60 deg/s
python3 -c "
print('t_s,angle_deg')
for i in range(1500):
    t = i * 0.01
    print(f'{t:.2f},{max(0.0, (t - 1.5) * 60.0):.3f}')" > "$TMP/labels_0.csv"
printf 't_s,angle_deg\n0.0,1\n0.01,oops\n' > "$TMP/bad.csv"

# the longest waits the bridge allows: a lock-stepped serve starved of the CPU is no stalled robot here
start_serve c "$scene" --lock-step --seed 1 || exit 1
timeout 120 "$SLIPSIM" collect --out "$TMP/real.h5" --demos 1 --objects train_a --open train_a=5 --json --quiet \
  --robot-ip 127.0.0.1 --rtde-port "$RTDE" --secondary-port "$SECONDARY" --dashboard-port "$DASHBOARD" \
  --gripper "modbus:$MODBUS" --tactile "$TACTILE" --tactile-grace-ms 200 --stale-arm-cycles 100 --allow-motion \
  --labels "$TMP/labels_%d.csv" > "$TMP/collect.json" 2> "$TMP/collect.err"
rc=$?
stop_serve
check "collect on the robot exit 0 (got $rc: $(tail -1 "$TMP/collect.err"))" test $rc -eq 0
check "one demonstration" test "$(json "$TMP/collect.json" 'd["demos"]')" -eq 1
check "it has frames" test "$(json "$TMP/collect.json" 'd["frames"]')" -gt 50
check "the stream's labels passed 180 deg" test "$(json "$TMP/collect.json" 'd["reached_180"]')" -eq 1
# a dataset recorded on the robot has no truth: dataset-stats times its slips from the labels
"$SLIPSIM" dataset-stats --data "$TMP/real.h5" --bootstrap 0 --json > "$TMP/stats.json" 2> "$TMP/stats.err"
check "dataset-stats of the robot's dataset (got $?: $(tail -1 "$TMP/stats.err"))" test -s "$TMP/stats.json"
check "its motion read from the labels" test "$(json "$TMP/stats.json" 'd["objects"][0]["timed_from_labels"]')" -eq 1
check "its labels passed 180 deg" test "$(json "$TMP/stats.json" 'd["objects"][0]["reached_180"]')" -eq 1
if /usr/bin/python3 -c 'import h5py' 2> /dev/null; then
  # the labels are the stream's, relative to the slip pose: they rise at 60 deg/s
  check "labels from the stream" /usr/bin/python3 - "$TMP/real.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
names = []
f.visit(lambda n: names.append(n))
label = [n for n in names if n.endswith("label_angle")][0]
t = [n for n in names if n.endswith("/time")][0]
a, tt = np.degrees(np.array(f[label])), np.array(f[t])
late = tt > tt[-1] - 1.0
slope = np.polyfit(tt[late], a[late], 1)[0]
print(f"label slope {slope:.1f} deg/s over the last second")
sys.exit(int(abs(slope - 60.0) > 1.0))
PY
fi

"$SLIPSIM" collect --out "$TMP/x.h5" --demos 1 --objects train_a --open train_a=5 --robot-ip 127.0.0.1 --tactile /dev/null \
  --allow-motion --labels "$TMP/bad.csv" > /dev/null 2> "$TMP/bad.err"
rc=$?
check "malformed stream: exit 2 (got $rc)" test $rc -eq 2
check "malformed stream: one line naming file and line" \
  bash -c "test \$(wc -l < '$TMP/bad.err') -eq 1 && grep -q 'bad.csv:3' '$TMP/bad.err'"
"$SLIPSIM" collect --out "$TMP/x.h5" --demos 1 --objects train_a --open train_a=5 --robot-ip 127.0.0.1 --tactile /dev/null \
  --labels "$TMP/labels_%d.csv" > /dev/null 2> "$TMP/nomotion.err"
check "without --allow-motion: exit 2" test $? -eq 2
[ "$fails" -eq 0 ] || { cat "$TMP/collect.err"; tail -5 "$TMP/c.serve.err"; }
exit $fails
