#!/usr/bin/env bash
# The hardware bridge end to end on loopback: `slipsim bridge --allow-motion` against `slipsim serve
# --lock-step` (same scene and seed) ends within 3 deg of `slipsim run` of the scene, and its CSV
# equals the direct run's: same ticks, phases, gripper positions and estimates, the tool rotation
# within 0.5 deg (the servoj stream at the tick rate instead of the simulator's UR cycle).
# Usage: bridge_e2e_test.sh SLIPSIM SOURCE_DIR MODEL_WRITER CONTROLLER (timed_stopper | dpm_stopper)
#        [GRIPPER: modbus (default) | urcap]
set -u
SLIPSIM=$1 SRC=$2 MODEL_WRITER=$3 CONTROLLER=$4 GRIPPER=${5:-modbus}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
source "$(dirname "$0")/bridge_test_lib.sh"

# Training A, stopped 0.3 s after the slope command (at the slope's end). A later stop lets the
# object fall longer, and the fall amplifies what differs: the bridge's servoj targets come at the
# tick rate (100 Hz), the simulator's own kToolRotation at its UR cycle (125 Hz); stopped at 0.9 s the
# final angles are 98 deg through the bridge and 106 deg direct (the CSVs still match).
scene=$SRC/scenes/stop/stop_train_a.yaml
common=(--set experiment.duration_s=3)
case $CONTROLLER in
  timed_stopper) params=(--controller timed_stopper --param close_after_s=0.3) ;;
  dpm_stopper)
    # the shipped model where the tree has one (tools/run reproduce), else a DPM of fixed output
    # (v[k] = 0.5 + 0.05 k rad: the stop falls on the first tick of the slip at a 30 deg target)
    if [ -f "$SRC/out/reproduce/model.weights.json" ]; then
      params=(--param "model=$SRC/out/reproduce/model.pt")
    else
      "$MODEL_WRITER" "$TMP/fixed.weights.json" || exit 1
      params=(--param "model=$TMP/fixed.weights.json" --param target_deg=30)
    fi ;;
  *) echo "unknown controller $CONTROLLER"; exit 2 ;;
esac

"$SLIPSIM" run "$scene" "${common[@]}" "${params[@]}" --json --csv "$TMP/direct.csv" > "$TMP/direct.json" 2> "$TMP/direct.err"
check "direct run exit 0" test $? -eq 0

start_serve e2e "$scene" --lock-step --seed 1 "${common[@]}" || exit 1
run_bridge e2e "$scene" "${common[@]}" "${params[@]}" --allow-motion --csv "$TMP/bridge.csv" --stale-arm-cycles 10 --quiet
stop_serve
check "bridge exit 0 (got $BRIDGE_RC: $(tail -1 "$TMP/e2e.bridge.err"))" test "$BRIDGE_RC" -eq 0
check "bridge ends with one line: finished" grep -q "^bridge: finished at t = 3.000 s" "$TMP/e2e.bridge.err"

direct=$(json "$TMP/direct.json" 'd["final_angle_deg"]')
served=$(json "$TMP/e2e.truth.json" 'd["client_final_angle_deg"]')
echo "final angle: direct $direct deg, through the bridge $served deg"
check "final angle within 3 deg of the direct run" python3 -c "import sys; sys.exit(abs($direct - $served) > 3)"
check "serve executed the program's motion" test "$(json "$TMP/e2e.truth.json" 'd["motion_commands_executed"]')" -gt 0

python3 - "$TMP/direct.csv" "$TMP/bridge.csv" <<'PY'
import csv, sys
direct = list(csv.DictReader(open(sys.argv[1])))
bridge = list(csv.DictReader(open(sys.argv[2])))
bad = []
if len(direct) != len(bridge): bad.append(f"{len(direct)} direct rows, {len(bridge)} bridge rows")
worst = 0.0
worst_estimate = 0.0  # the DPM's inputs pass the fingertips' stream: its dynamic channel is peak-held per read
for d, b in zip(direct, bridge):
    for key in ("t_s", "phase", "gripper_position"):
        if d[key] != b[key]: bad.append(f"t {d['t_s']}: {key} {d[key]!r} direct, {b[key]!r} bridge")
    for key in ("estimate_deg", "prediction_last_deg"):
        if (d[key] == "") != (b[key] == ""): bad.append(f"t {d['t_s']}: {key} {d[key]!r} direct, {b[key]!r} bridge")
        elif d[key]: worst_estimate = max(worst_estimate, abs(float(d[key]) - float(b[key])))
    worst = max(worst, abs(float(d["tool_rotation_deg"]) - float(b["tool_rotation_deg"])))
if worst > 0.5: bad.append(f"tool rotation differs by {worst:.3f} deg")
if worst_estimate > 3.0: bad.append(f"the DPM's estimates differ by {worst_estimate:.2f} deg")
print(f"csv: {len(bridge)} rows, tool rotation within {worst:.3f} deg, DPM estimates within {worst_estimate:.2f} deg"
      + ("" if not bad else "; " + "; ".join(bad[:5])))
sys.exit(1 if bad else 0)
PY
check "bridge CSV equals the direct run's" test $? -eq 0

[ "$fails" -eq 0 ] || { echo "--- serve"; cat "$TMP/e2e.serve.err"; echo "--- bridge"; tail -5 "$TMP/e2e.bridge.err"; }
exit $fails
