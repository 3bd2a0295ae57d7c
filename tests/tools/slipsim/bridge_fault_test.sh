#!/usr/bin/env bash
# The hardware bridge against a faulty `slipsim serve`: the fault at t = 1.5 s of a lock-stepped
# timed_stopper episode (Training A: slipping by then, the controller's own close comes at 1.8 s).
# (UR connections dropped, a state package delayed past the window, a malformed package, the gripper's
# serial link gone, the tactile stream stalled, a protective stop.) The bridge stops with exit code 3 and one line naming the fault, at the fault's tick (up to its
# detection window); serve then reports the simulated arm stopped and the gripper closed (where the
# gripper's own link is gone, the arm stopped: the gripper keeps its last request).
# A dry run: the bridge against serve in real time sends nothing (counted on the server side).
# Bad input is one line and exit 2; a robot that is not there, one line and exit 4.
# Usage: bridge_fault_test.sh SLIPSIM SOURCE_DIR CASE (drop_rtde | delay | gripper_gone | tactile_stall |
#        protective_stop | malformed | dry_run | bad_input)
set -u
SLIPSIM=$1 SRC=$2 CASE=$3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
source "$(dirname "$0")/bridge_test_lib.sh"
scene=$SRC/scenes/stop/stop_train_a.yaml
common=(--set experiment.duration_s=3)
params=(--controller timed_stopper --param close_after_s=0.9)
fault_at=1.5

if [ "$CASE" = dry_run ]; then
  start_serve dry "$scene" --duration 4 "${common[@]}" || exit 1
  run_bridge dry "$scene" "${common[@]}" "${params[@]}" --duration-s 1.5 --stale-arm-cycles 10
  kill -TERM "$SERVE_PID"; wait "$SERVE_PID"
  check "dry run exit 0 (got $BRIDGE_RC: $(tail -1 "$TMP/dry.bridge.err"))" test "$BRIDGE_RC" -eq 0
  check "dry run logs what it would send" grep -q "would send gripper" "$TMP/dry.bridge.err"
  for key in programs_accepted motion_commands_executed rtde_inputs_received gripper_requests motion_requests; do
    check "serve counted no $key" test "$(json "$TMP/dry.truth.json" "d['$key']")" -eq 0
  done
  exit $fails
fi

if [ "$CASE" = bad_input ]; then
  "$SLIPSIM" bridge "$scene" --robot-ip 127.0.0.1 --tactile /dev/null --gripper serial --controller timed_stopper \
    > /dev/null 2> "$TMP/b.err"
  rc=$?
  check "a bad --gripper: exit 2 (got $rc)" test $rc -eq 2
  check "a bad --gripper: one line naming it" bash -c "test \$(wc -l < '$TMP/b.err') -eq 1 && grep -q 'gripper serial' '$TMP/b.err'"
  # the scene's model path made one that cannot exist (the shipped one may have been trained here)
  sed "s#model: out/reproduce/model.pt#model: $TMP/no_model.pt#" "$scene" > "$TMP/no_model_scene.yaml"
  "$SLIPSIM" bridge "$TMP/no_model_scene.yaml" --robot-ip 127.0.0.1 --tactile /dev/null > /dev/null 2> "$TMP/m.err"
  rc=$?
  check "a scene's model that is missing: exit 2 (got $rc)" test $rc -eq 2
  # nothing listens on port 1 of this machine
  "$SLIPSIM" bridge "$scene" --robot-ip 127.0.0.1 --dashboard-port 1 --rtde-port 1 --tactile /dev/null \
    --controller timed_stopper > /dev/null 2> "$TMP/c.err"
  rc=$?
  check "no robot: exit 4 (got $rc)" test $rc -eq 4
  check "no robot: the last line says it could not connect" grep -q "^bridge: could not connect: " "$TMP/c.err"
  exit $fails
fi

case $CASE in
  drop_rtde) fault=(--fault-drop-rtde-at $fault_at); words="[Cc]onnection (closed|reset)|closed by peer" ;;
  malformed) fault=(--fault-malformed-at $fault_at); words="rtde" ;;
  delay) fault=(--fault-delay-at $fault_at --fault-delay-cycles 20); words="at most 10 cycles, 80 ms, for the next state\): .*no data package within 0.080 s" ;;
  gripper_gone) fault=(--fault-gripper-gone-at $fault_at); words="gripper" ;;
  tactile_stall) fault=(--fault-tactile-stall-at $fault_at); words="tactile: no fresh frame in 3 ticks" ;;
  protective_stop) fault=(--fault-protective-stop-at $fault_at); words="PROTECTIVE_STOP" ;;
  *) echo "unknown case $CASE"; exit 2 ;;
esac
start_serve f "$scene" --lock-step --seed 1 "${common[@]}" "${fault[@]}" || exit 1
run_bridge f "$scene" "${common[@]}" "${params[@]}" --allow-motion --stale-arm-cycles 10 --quiet
stop_serve
last=$(tail -1 "$TMP/f.bridge.err")
echo "bridge: $last"
check "exit code 3 (got $BRIDGE_RC)" test "$BRIDGE_RC" -eq 3
check "one line says why" test "$(grep -c '^bridge: STOPPED' "$TMP/f.bridge.err")" -eq 1
check "the last line names the fault" grep -Eq "$words" <<< "$last"
# when: the fault's tick (the bridge's clock is the episode's: the same as serve's here)
at=$(sed -n 's/^bridge: STOPPED at t = \([0-9.]*\) s.*/\1/p' <<< "$last")
window=$(case $CASE in delay) echo 0.12 ;; tactile_stall) echo 0.04 ;; *) echo 0.02 ;; esac)
check "stopped at the fault ($at s, fault at $fault_at s, window $window s)" \
  python3 -c "import sys; t=float('${at:-nan}'); sys.exit(not ($fault_at - 0.011 <= t <= $fault_at + $window))"
check "serve: the arm stopped" test "$(json "$TMP/f.truth.json" 'd["arm_stopped"]')" = True
if [ "$CASE" != gripper_gone ]; then
  check "serve: the gripper closed" test "$(json "$TMP/f.truth.json" 'd["gripper_closed"]')" = True
fi
[ "$fails" -eq 0 ] || { echo "--- serve"; cat "$TMP/f.serve.err"; echo "--- bridge"; tail -5 "$TMP/f.bridge.err"; }
exit $fails
