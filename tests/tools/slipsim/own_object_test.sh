#!/usr/bin/env bash
# "Bring your own object" (README) end to end on a plain cylinder URDF without a sidecar:
# inspect -> slip -> gridsearch -> object-template (fed back: the same grid search) -> a tiny
# model -> evaluate -> render headless; and the one-line errors of objects that cannot be grasped.
set -uo pipefail
slipsim="$1"
root="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fails=0
passes=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; fails=$((fails + 1)); fi
}
expect_bad() {  # expect_bad NAME EXPECTED_SUBSTRING ARGS...: exit 2, one line on stderr, nothing on stdout
  local name="$1" expected="$2"; shift 2
  "$slipsim" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  check "$name: exit code 2 (got $rc)" test "$rc" -eq 2
  check "$name: one line on stderr" test "$(wc -l <"$tmp/err")" -eq 1
  check "$name: stdout empty" test ! -s "$tmp/out"
  check "$name: message has '$expected' ($(cat "$tmp/err"))" grep -qF -- "$expected" "$tmp/err"
}
can="$tmp/can.urdf"
cp "$root/tests/testdata/objects/cyl_d40_l200_m200.urdf" "$can"

# inspect: what will be simulated, the inferred values marked
"$slipsim" inspect "$can" >"$tmp/inspect.txt"
check "inspect exit 0" test $? -eq 0
# (40 x 200 mm: 30 mm below the COM, the default, its far end would reach 72.8 mm from the grasp axis,
# past the palm, 55 mm behind the pads; 55 mm below, 49.2 mm: at most the palm less 5 mm)
check "inspect names the inferred grasp frame" grep -q "inferred: grasp frame at (0, 0, -55) mm" "$tmp/inspect.txt"
check "inspect says why the grasp moved" grep -qF "moved to 55 mm below the COM (default 30 mm): its far end reached 72.8 mm from the grasp axis, more than the gripper's palm (55.0 mm behind the pads) less 5.0 mm; now 49.2 mm" "$tmp/inspect.txt"
"$slipsim" inspect "$can" --json --material metal --grasp-offset-mm 40 >"$tmp/inspect.json"
check "inspect --json: the object block with the options' values" python3 - "$tmp/inspect.json" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))["object"]
assert o["material"] == "metal" and o["lateral_friction"] == 0.6, o
assert abs(o["grasp_origin_m"][2] + 0.040) < 1e-9 and abs(o["surface_radius_m"] - 0.020) < 1e-4, o
assert o["grasp_note"] == "", o  # an offset given is used as given
assert "surface_radius_mm" in o["inferred"] and "lateral_friction" in o["material_inferred"], o
PY

# slip: runs, and says once what it inferred
"$slipsim" slip --object "$can" --open 8 --seconds 1 --json >"$tmp/slip.json" 2>"$tmp/slip.err"
check "slip exit 0" test $? -eq 0
check "slip notes the inferred values in one line" test "$(grep -c "^note: $can: no contact sidecar, inferred: material plastic" "$tmp/slip.err")" -eq 1

# gridsearch, then the template fed back as the sidecar: the same search
"$slipsim" gridsearch --object "$can" --json >"$tmp/grid1.json" 2>/dev/null
check "gridsearch exit 0" test $? -eq 0
opening=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["opening_units"])' "$tmp/grid1.json")
check "gridsearch finds an opening in 0..15 ($opening)" test "$opening" -ge 0 -a "$opening" -le 15
check "gridsearch records its physics step (1 ms)" python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["dt_ms"] == 1' "$tmp/grid1.json"
"$slipsim" object-template "$can" >"$tmp/template.out"
check "object-template writes the sidecar" test -s "$tmp/can.contact.yaml"
check "the template comments every value" test "$(grep -cE '^ +[a-z_]+: .+ # ' "$tmp/can.contact.yaml")" -ge 18
expect_bad template_no_overwrite "$tmp/can.contact.yaml: exists, not overwritten" object-template "$can"
"$slipsim" gridsearch --object "$can" --json >"$tmp/grid2.json" 2>"$tmp/grid2.err"
check "the template gives the same grid search" cmp -s "$tmp/grid1.json" "$tmp/grid2.json"
check "with a complete sidecar nothing is inferred" test ! -s "$tmp/grid2.err"

# a tiny model from the object's own demonstrations, then the stopping experiment with it
"$slipsim" collect --out "$tmp/demos.h5" --demos 6 --objects "$can" --open "$can=$opening" --jobs 2 --quiet >/dev/null 2>&1
check "collect exit 0" test $? -eq 0
"$slipsim" train --data "$tmp/demos.h5" --out "$tmp/tiny.pt" --hidden 4 --dense1 8 --dense2 8 --epochs 1 --threads 1 \
  --quiet >/dev/null 2>&1
check "train exit 0" test $? -eq 0
"$slipsim" evaluate --model "$tmp/tiny.pt" --objects "$can" --trials 1 --max-duration-s 4 --json -j 1 \
  >"$tmp/eval.json" 2>"$tmp/eval.err"
check "evaluate exit 0" test $? -eq 0
check "evaluate grid-searched the user's object" python3 - "$tmp/eval.json" "$opening" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))["objects"][0]
assert o["opening_units"] == int(sys.argv[2]) and len(o["controllers"][0]["offsets_deg"]) == 1, o
PY
check "evaluate's progress into a file: plain lines" test "$(grep -c $'\r' "$tmp/eval.err")" -eq 0

# a slip scene of the object, rendered headless
printf 'format: slipsim-scene-1\nslip:\n  object: can.urdf\n  open_units: %s\n  seconds: 1\n' "$opening" >"$tmp/can_slip.yaml"
"$slipsim" render "$tmp/can_slip.yaml" --out "$tmp/frames" --seconds 0.4 --fps 5 --width 160 --height 120 \
  --backend null --no-video --json >"$tmp/render.json" 2>"$tmp/render.err"
check "render exit 0" test $? -eq 0
check "render writes frames" test -s "$tmp/frames/frame_00000.png"

# objects that cannot be grasped, and bad numbers: one line each, naming the problem and a file that exists
sed 's/<origin xyz="0 0 0" rpy="0 0 0"\/>/<origin xyz="nan 0 0" rpy="0 0 0"\/>/' "$can" >"$tmp/nan.urdf"
expect_bad nan_attribute "$tmp/nan.urdf:6: link 'body': attribute 'xyz' of <origin> is 'nan 0 0': not a finite number" \
  inspect "$tmp/nan.urdf"
sed 's/radius="0.02"/radius="0.045"/g' "$can" >"$tmp/wide.urdf"
expect_bad too_wide "$tmp/wide.urdf: link 'body': 90.0 mm wide across the grasp axis at the grasp frame, more than the gripper's 85.0 mm stroke" \
  slip --object "$tmp/wide.urdf" --open 5
expect_bad grasp_outside "$tmp/can2.urdf: link 'body': the grasp frame at (0.0, 0.0, -120.0) mm in the body link lies outside the body (it reaches 100.0 mm below the COM" \
  gridsearch --object "$(cp "$can" "$tmp/can2.urdf"; echo "$tmp/can2.urdf")" --grasp-offset-mm 120
printf 'format: slipsim-contact-1\nobject:\n  grasp_frame: handle\n' >"$tmp/can2.contact.yaml"
expect_bad sidecar_missing_link "$tmp/can2.contact.yaml: key 'grasp_frame': grasp frame 'handle' is not a link of $tmp/can2.urdf" \
  slip --object "$tmp/can2.urdf" --open 5
printf 'format: slipsim-contact-1\nlinks:\n  body:\n    patch_width_mm: 0\n' >"$tmp/can2.contact.yaml"
expect_bad sidecar_no_patch "$tmp/can2.contact.yaml: link 'body': no contact patch" slip --object "$tmp/can2.urdf" --open 5
"$slipsim" slip --object "$can" --open 5 --material jelly >/dev/null 2>"$tmp/err"
check "an unknown --material: exit 2 (got $?)" test $? -eq 2
check "an unknown --material names the presets" grep -q "plastic" "$tmp/err"

echo "own object: $passes passed, $fails failed"
test "$fails" -eq 0
