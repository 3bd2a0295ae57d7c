#!/usr/bin/env bash
# The hardware bridge end to end on loopback: `slipsim bridge --allow-motion` against `slipsim serve
# --lock-step` (same scene and seed) ends within 3 deg of `slipsim run` of the scene, and its CSV
# equals the direct run's within the latency the bridge adds:
# - same ticks, phases and gripper positions;
# - the DPM's estimate and last prediction equal (to the CSV's 1e-4 deg) until the arm first moves or
#   the gripper gets its second request (serve starts the physics at the first): every tactile frame,
#   the open-gripper baseline included, reaches the controller unchanged, once, in its own tick;
# - from then on, within the latency of the UR cycle. serve streams every UR cycle (a CB3: 125 Hz),
#   the bridge ticks at 100 Hz on the first state package at or after each tick's time and steps the
#   tool rotation servo once per package, so the arm takes the same servoj targets at the same UR
#   cycles as the simulator's own drive: on the ticks that fall on a UR cycle (one in four) the tool
#   rotation equals the direct run's to the CSV's 1e-4 deg. What the bridge adds: the tick's arm
#   state and gripper status are that package's, 0 to 6 ms after the tick (on the slope the tool
#   rotation is up to 0.4 deg ahead), and the gripper request reaches the gripper at that package's
#   cycle, 0 to 6 ms after the tick. So a phase that waits on the tool rotation (the slope's end) or
#   on the gripper may change a tick earlier, and the close with it: phase and gripper position
#   each equal the direct run's value of the tick before, at or after; the DPM's estimate and last
#   prediction lie within the direct run's values of those ticks, give or take 1 deg plus the gap
#   between the two runs' final angles (the DPM reads the object where the latency left it); the tool
#   rotation within 0.5 deg.
# Usage: bridge_e2e_test.sh SLIPSIM SOURCE_DIR MODEL_WRITER CONTROLLER (timed_stopper | dpm_stopper)
#        [GRIPPER: modbus (default) | urcap] [OBJECT: train_a (default) | train_b]
set -u
SLIPSIM=$1 SRC=$2 MODEL_WRITER=$3 CONTROLLER=$4 GRIPPER=${5:-modbus} OBJECT=${6:-train_a}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
source "$(dirname "$0")/bridge_test_lib.sh"

# Training A (519 g, deformable) or Training B (99 g, rigid: its slip is marginal), stopped 0.3 s
# after the slope command (at the slope's end). A later stop lets the object fall longer, and the
# fall amplifies what differs (the close 0 to 6 ms later).
case $OBJECT in
  train_a|train_b) scene=$SRC/scenes/stop/stop_$OBJECT.yaml ;;
  *) echo "unknown object $OBJECT"; exit 2 ;;
esac
common=(--set experiment.duration_s=3)
case $CONTROLLER in
  timed_stopper) params=(--controller timed_stopper --param close_after_s=0.3) ;;
  dpm_stopper)
    # the shipped model where the tree has one (tools/run reproduce), else a DPM of fixed output
    # (v[k] = 0.5 + 0.05 k rad: with the paper's rule, max_rise_deg_s=0, the stop falls on the first
    # tick of the slip at a 30 deg target; the default rise limit would put it 7 frames later, on
    # whichever tick the ramp reaches the target, where the two latencies above can add up to 2 ticks)
    if [ -f "$SRC/out/reproduce/model.weights.json" ]; then
      params=(--param "model=$SRC/out/reproduce/model.pt")
    else
      "$MODEL_WRITER" "$TMP/fixed.weights.json" || exit 1
      params=(--param "model=$TMP/fixed.weights.json" --param target_deg=30 --param max_rise_deg_s=0)
    fi ;;
  *) echo "unknown controller $CONTROLLER"; exit 2 ;;
esac

"$SLIPSIM" run "$scene" "${common[@]}" "${params[@]}" --json --csv "$TMP/direct.csv" > "$TMP/direct.json" 2> "$TMP/direct.err"
check "direct run exit 0" test $? -eq 0

# this test compares trajectories, not timing (bridge_fault_test checks the stale-state stops): the
# bridge waits as long as it may for each state and frame, so that a lock-stepped serve starved of the
# CPU on a busy machine (a parallel ctest) is not taken for a stalled robot
start_serve e2e "$scene" --lock-step --seed 1 "${common[@]}" || exit 1
TACTILE_GRACE_MS=200 run_bridge e2e "$scene" "${common[@]}" "${params[@]}" --allow-motion --csv "$TMP/bridge.csv" \
  --stale-arm-cycles 100 --quiet
stop_serve
check "bridge exit 0 (got $BRIDGE_RC: $(tail -1 "$TMP/e2e.bridge.err"))" test "$BRIDGE_RC" -eq 0
check "bridge ends with one line: finished" grep -q "^bridge: finished at t = 3.000 s" "$TMP/e2e.bridge.err"

direct=$(json "$TMP/direct.json" 'd["final_angle_deg"]')
served=$(json "$TMP/e2e.truth.json" 'd["client_final_angle_deg"]')
echo "final angle: direct $direct deg, through the bridge $served deg"
check "final angle within 3 deg of the direct run" python3 -c "import sys; sys.exit(abs($direct - $served) > 3)"
check "serve executed the program's motion" test "$(json "$TMP/e2e.truth.json" 'd["motion_commands_executed"]')" -gt 0

python3 - "$TMP/direct.csv" "$TMP/bridge.csv" "$direct" "$served" <<'PY'
import csv, sys
direct = list(csv.DictReader(open(sys.argv[1])))
bridge = list(csv.DictReader(open(sys.argv[2])))
bad = []
if len(direct) != len(bridge): bad.append(f"{len(direct)} direct rows, {len(bridge)} bridge rows")
# after the latency the two objects end at angles that differ by the final angles' gap; the DPM
# reads that gap too, on top of the 1 deg the window allows
LATENCY_TICKS, EXACT_DEG = 1, 1e-4
AFTER_MOTION_DEG = 1.0 + abs(float(sys.argv[3]) - float(sys.argv[4]))
# exact until the first command that reaches the simulator at a UR cycle after its tick: the arm's
# first motion, or a gripper request after the first (serve starts the physics at the first command)
requests = [k for k, b in enumerate(bridge) if b["gripper_request"]]
moved = min(next((k for k, b in enumerate(bridge) if b["arm_command"] != "hold"), len(bridge)),
            requests[1] if len(requests) > 1 else len(bridge))
worst_tool = worst_same_tick = worst_before = 0.0
worst_excess = {"estimate_deg": 0.0, "prediction_last_deg": 0.0}
# the tool rotation on the ticks of each residue mod 4 (125 Hz cycles under 100 Hz ticks: one class
# of ticks falls on a UR cycle, whose state package is the tick's own moment)
worst_tool_class = [0.0] * 4
later = {"phase": 0, "gripper_position": 0}  # ticks that match the window but not the same tick
for k, (d, b) in enumerate(zip(direct, bridge)):
    if d["t_s"] != b["t_s"]: bad.append(f"row {k}: t_s {d['t_s']!r} direct, {b['t_s']!r} bridge")
    window_rows = direct[max(0, k - LATENCY_TICKS):k + LATENCY_TICKS + 1]
    if b["phase"] not in [r["phase"] for r in window_rows]:
        bad.append(f"t {d['t_s']}: phase {b['phase']!r} bridge, direct around it {[r['phase'] for r in window_rows]}")
    elif b["phase"] != d["phase"]: later["phase"] += 1
    positions = [int(r["gripper_position"]) for r in window_rows]
    if not min(positions) <= int(b["gripper_position"]) <= max(positions):
        bad.append(f"t {d['t_s']}: gripper_position {b['gripper_position']} bridge, direct around it {positions}")
    elif b["gripper_position"] != d["gripper_position"]: later["gripper_position"] += 1
    tool = abs(float(d["tool_rotation_deg"]) - float(b["tool_rotation_deg"]))
    worst_tool = max(worst_tool, tool)
    worst_tool_class[k % 4] = max(worst_tool_class[k % 4], tool)
    for key in ("estimate_deg", "prediction_last_deg"):
        if (d[key] == "") != (b[key] == ""):
            bad.append(f"t {d['t_s']}: {key} {d[key]!r} direct, {b[key]!r} bridge")
            continue
        if not d[key]: continue
        v = float(b[key])
        worst_same_tick = max(worst_same_tick, abs(float(d[key]) - v))
        if k < moved:
            worst_before = max(worst_before, abs(float(d[key]) - v))
        else:
            window = [float(r[key]) for r in direct[max(0, k - LATENCY_TICKS):k + LATENCY_TICKS + 1] if r[key]]
            worst_excess[key] = max(worst_excess[key], min(window) - v, v - max(window))
if worst_tool > 0.5: bad.append(f"tool rotation differs by {worst_tool:.3f} deg")
if min(worst_tool_class) > EXACT_DEG:
    bad.append(f"no class of ticks on a UR cycle has the direct run's tool rotation: {worst_tool_class}")
if worst_before > EXACT_DEG: bad.append(f"before the first latent command the DPM's outputs differ by {worst_before:.4f} deg")
for key, excess in worst_excess.items():
    if excess > AFTER_MOTION_DEG:
        bad.append(f"{key} leaves the direct run's {LATENCY_TICKS}-tick window by {excess:.2f} deg (allowed {AFTER_MOTION_DEG:.2f})")
print(f"csv: {len(bridge)} rows, the first latent command at t = {bridge[moved]['t_s'] if moved < len(bridge) else '-'} s; "
      f"tool rotation within {worst_tool:.3f} deg, on the ticks at a UR cycle within {min(worst_tool_class):.4f} deg; "
      f"phase {later['phase']} and gripper position {later['gripper_position']} ticks from a neighbour tick; DPM outputs before that within {worst_before:.4f} deg, after it "
      f"within the direct run's {LATENCY_TICKS}-tick window +{worst_excess['estimate_deg']:.2f} deg (estimate), "
      f"+{worst_excess['prediction_last_deg']:.2f} deg (last prediction); same tick within {worst_same_tick:.2f} deg"
      + ("" if not bad else "; " + "; ".join(bad[:5])))
sys.exit(1 if bad else 0)
PY
check "bridge CSV equals the direct run's" test $? -eq 0

[ "$fails" -eq 0 ] || { echo "--- serve"; cat "$TMP/e2e.serve.err"; echo "--- bridge"; tail -5 "$TMP/e2e.bridge.err"; }
exit $fails
