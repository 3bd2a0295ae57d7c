# Shared by the bridge's end-to-end tests: start `slipsim serve` on ports the OS picks and read its
# ports and device paths back; run `slipsim bridge` against it; small checks.
# Needs: SLIPSIM (the binary), TMP (a scratch folder).

fails=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi
}

# start_serve TAG SCENE [serve options]: sets SERVE_PID, RTDE, SECONDARY, DASHBOARD, URCAP, MODBUS, TACTILE
start_serve() {
  local tag=$1 scene=$2; shift 2
  "$SLIPSIM" serve "$scene" --rtde-port 0 --primary-port 0 --secondary-port 0 --dashboard-port 0 --urcap-port 0 \
    --truth-json "$TMP/$tag.truth.json" "$@" > "$TMP/$tag.serve.out" 2> "$TMP/$tag.serve.err" &
  SERVE_PID=$!
  for _ in $(seq 1 300); do
    grep -q '^ready$' "$TMP/$tag.serve.out" 2> /dev/null && break
    kill -0 "$SERVE_PID" 2> /dev/null || break
    sleep 0.1
  done
  if ! grep -q '^ready$' "$TMP/$tag.serve.out"; then
    echo "serve did not come up:"; cat "$TMP/$tag.serve.err"; return 1
  fi
  value() { awk -v k="$1" '$1 == k { print $2 }' "$TMP/$tag.serve.out"; }
  RTDE=$(value rtde_port); SECONDARY=$(value secondary_port); DASHBOARD=$(value dashboard_port)
  URCAP=$(value urcap_port); MODBUS=$(value modbus_device); TACTILE=$(value tactile_device)
}

# run_bridge TAG SCENE [bridge options]: sets BRIDGE_RC; stderr in $TMP/TAG.bridge.err. The gripper
# over Modbus RTU on serve's pty, or over its URCap socket when GRIPPER=urcap; TACTILE_GRACE_MS
# (default 100) is the bridge's wait for each tick's tactile frame
run_bridge() {
  local tag=$1 scene=$2; shift 2
  timeout 120 "$SLIPSIM" bridge "$scene" --robot-ip 127.0.0.1 --rtde-port "$RTDE" --secondary-port "$SECONDARY" \
    --dashboard-port "$DASHBOARD" --urcap-port "$URCAP" --gripper "$([ "${GRIPPER:-modbus}" = urcap ] && echo urcap || echo "modbus:$MODBUS")" --tactile "$TACTILE" \
    --tactile-grace-ms "${TACTILE_GRACE_MS:-100}" "$@" > "$TMP/$tag.bridge.out" 2> "$TMP/$tag.bridge.err"
  BRIDGE_RC=$?
}

# stop_serve: waits for serve to end by itself (it lingers briefly after the client), else ends it
stop_serve() {
  for _ in $(seq 1 100); do
    kill -0 "$SERVE_PID" 2> /dev/null || break
    sleep 0.1
  done
  if kill -0 "$SERVE_PID" 2> /dev/null; then kill -TERM "$SERVE_PID"; fi
  wait "$SERVE_PID"
}

json() {  # json FILE EXPR: a value of a JSON file (python expression on d)
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}
