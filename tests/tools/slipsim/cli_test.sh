#!/usr/bin/env bash
# slipsim's command line: bad input gives one line and exit code 2; inspect --json reports the UR5;
# every subcommand has --help; scene runs are deterministic.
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

# bad files: exit 2, exactly one line on stderr naming the file, nothing on stdout
expect_bad() {  # expect_bad NAME EXPECTED_SUBSTRING ARGS...
  local name="$1" expected="$2"; shift 2
  "$slipsim" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  check "$name: exit code 2 (got $rc)" test "$rc" -eq 2
  check "$name: one line on stderr" test "$(wc -l <"$tmp/err")" -eq 1
  check "$name: stdout empty" test ! -s "$tmp/out"
  check "$name: message has '$expected'" grep -qF -- "$expected" "$tmp/err"
}
printf '<robot name="r">\n<link name="a">\n</robot>\n' >"$tmp/malformed.urdf"
printf '<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link><joint name="j" type="hinge"><parent link="a"/><child link="b"/></joint></robot>\n' >"$tmp/hinge.urdf"
printf 'format: slipsim-scene-1\nduration_s: 1\nbogus: 3\n' >"$tmp/bad_scene.yaml"
expect_bad missing_urdf "$tmp/none.urdf: file not found" inspect "$tmp/none.urdf"
expect_bad malformed_urdf "$tmp/malformed.urdf:3: malformed XML" inspect "$tmp/malformed.urdf"
expect_bad unknown_joint "joint 'j': unknown joint type 'hinge'" inspect "$tmp/hinge.urdf"
expect_bad bad_scene "$tmp/bad_scene.yaml:3: key 'bogus': unknown key" run "$tmp/bad_scene.yaml"
expect_bad missing_scene "scene file not found" run "$tmp/none.yaml"
expect_bad unknown_object "no_such_object: no such object or file" slip --object no_such_object --open 3
expect_bad unknown_object_grid "no_such_object: no such object or file" gridsearch --object no_such_object

# calibrated openings hold for the step their grid search ran at (the file's physics_step_ms)
sed 's/^  physics_step_ms: 1$/  physics_step_ms: 0.5/' "$root/assets/calibration/calibration.yaml" >"$tmp/cal05.yaml"
check "the shipped calibration records a 1 ms step" grep -q '^  physics_step_ms: 0.5$' "$tmp/cal05.yaml"
expect_bad step_mismatch "were grid-searched at a 1 ms step and this scene steps at 0.5 ms" \
  run "$root/scenes/slip/slip_train_b.yaml" --set world.dt_ms=0.5
SLIPSIM_CALIBRATION="$tmp/cal05.yaml" "$slipsim" run "$root/scenes/slip/slip_train_b.yaml" --set world.dt_ms=0.5 \
  --duration-s 0.05 >/dev/null 2>"$tmp/err"
check "a 0.5 ms scene takes a 0.5 ms calibration's opening" test $? -eq 0
SLIPSIM_CALIBRATION="$tmp/cal05.yaml" "$slipsim" run "$root/scenes/slip/slip_train_b.yaml" >/dev/null 2>"$tmp/err"
check "and a 1 ms scene does not" grep -qF "were grid-searched at a 0.5 ms step and this scene steps at 1 ms" "$tmp/err"

# inspect the UR5: 6 revolute joints in RTDE order
"$slipsim" inspect "$root/assets/robots/ur5/ur5.urdf" --json >"$tmp/ur5.json"
check "inspect --json exit 0" test $? -eq 0
check "6 movable joints in RTDE order" python3 - "$tmp/ur5.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
order = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
types = {j["name"]: j["type"] for j in d["joints"]}
assert d["movable_joints"] == order, d["movable_joints"]
assert all(types[n] == "revolute" for n in order)
assert abs(d["moving_mass_kg"] - 16.9939) < 1e-6, d["moving_mass_kg"]
PY

# every subcommand answers --help
for sub in inspect run objects slip gridsearch; do
  "$slipsim" "$sub" --help >"$tmp/help" 2>&1
  check "$sub --help" test $? -eq 0
done

# objects: the eight of Table I
check "objects lists 8" test "$("$slipsim" objects --json | python3 -c 'import json,sys; print(len(json.load(sys.stdin)))')" -eq 8

# a scene twice: identical trajectory hash
h1=$("$slipsim" run "$root/scenes/basics/basics_arm_hold.yaml" --duration-s 0.3 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["trajectory_hash"])')
h2=$("$slipsim" run "$root/scenes/basics/basics_arm_hold.yaml" --duration-s 0.3 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["trajectory_hash"])')
check "deterministic scene hash ($h1 vs $h2)" test -n "$h1" -a "$h1" = "$h2"

# a free slip: JSON with the model quantities, the CSV with 58 tactile columns, same seed same numbers
"$slipsim" slip --object train_b --open 9 --seconds 1 --json --csv "$tmp/slip.csv" > "$tmp/slip1.json"
check "slip exit 0" test $? -eq 0
"$slipsim" slip --object train_b --open 9 --seconds 1 --json > "$tmp/slip2.json"
check "slip deterministic" cmp -s "$tmp/slip1.json" "$tmp/slip2.json"
check "slip JSON has the hand-check quantities" python3 - "$tmp/slip1.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
m = d["model"]
assert abs(m["mass_kg"] - 0.099) < 1e-9 and m["com_distance_m"] > 0 and m["inertia_about_grasp_axis_kg_m2"] > 0
assert m["torsional_limit_per_pad_n_m"] > 0 and len(d["trajectory_t_s_angle_deg"]) == 100
PY
check "slip CSV: header + 100 rows of 63 columns" python3 - "$tmp/slip.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0][:2] == ["t_s", "angle_deg"] and len(rows) == 101 and all(len(r) == 63 for r in rows)
PY

# controlled experiments (run) and the stopping evaluation (evaluate): errors exit 2 with one line
stop="$root/scenes/stop/stop_train_b.yaml"
printf 'format: slipsim-scene-1\nexperiment:\n  object: train_b\n  latency: {ur_cycle_ms: 2.5}\ncontroller: {name: timed_stopper}\n' >"$tmp/bad_latency.yaml"
expect_bad run_bad_latency "key 'ur_cycle_ms': the physics step" run "$tmp/bad_latency.yaml"
expect_bad run_bad_set "expected dotted.key=value" run "$stop" --set experiment.target_deg
expect_bad run_set_unknown_key "key 'bogus': unknown key in 'experiment'" run "$stop" --set experiment.bogus=1
expect_bad run_unknown_controller "unknown controller 'no_such' (known:" run "$stop" --controller no_such
expect_bad run_unknown_param "unknown parameter 'bogus' for controller 'timed_stopper'" run "$stop" --controller timed_stopper --param bogus=1
expect_bad run_bad_param_value "'close_after_s': 'x' is not a number" run "$stop" --controller timed_stopper --param close_after_s=x
expect_bad run_missing_model "/no/model.pt" run "$stop" --set controller.params.model=/no/model.pt
expect_bad run_param_plain_scene "need a scene with an 'experiment' block" run "$root/scenes/basics/basics_arm_hold.yaml" --param a=1
expect_bad evaluate_no_model "needs --model" evaluate --objects train_b --trials 1
expect_bad evaluate_unknown_object "no_such_object: no such object or file" evaluate --controller oracle_stopper --objects no_such_object
expect_bad evaluate_unknown_controller "unknown controller 'no_such'" evaluate --controller no_such --objects train_b
expect_bad evaluate_zero_trials "--trials: at least 1" evaluate --controller oracle_stopper --trials 0
expect_bad evaluate_sweep_not_dpm "--lookahead-sweep: only for" evaluate --controller timed_stopper --lookahead-sweep
# the calibration file (openings, lookahead): a missing or malformed one is one line naming it, exit 2
printf 'format: slipsim-calibration-1\nopenings: {}\n' >"$tmp/bad_calibration.yaml"
SLIPSIM_CALIBRATION="$tmp/none.yaml" expect_bad calibration_missing "$tmp/none.yaml: calibration file not found" \
  run "$stop"
SLIPSIM_CALIBRATION="$tmp/bad_calibration.yaml" expect_bad calibration_malformed \
  "$tmp/bad_calibration.yaml:2: key 'provenance': missing in 'openings'" run "$root/scenes/slip/slip_train_a.yaml"
"$slipsim" evaluate --help >"$tmp/help" 2>&1
check "evaluate --help" test $? -eq 0

# an oracle run says so in text, JSON and CSV; the CSV has one row per tick
"$slipsim" run "$stop" --controller oracle_stopper --set experiment.duration_s=2 >"$tmp/oracle.txt"
check "oracle run exit 0" test $? -eq 0
check "oracle text says ORACLE" grep -q "^ORACLE:" "$tmp/oracle.txt"
"$slipsim" run "$stop" --controller oracle_stopper --set experiment.duration_s=2 --json --csv "$tmp/oracle.csv" >"$tmp/oracle.json"
check "oracle JSON and CSV" python3 - "$tmp/oracle.json" "$tmp/oracle.csv" "$root/assets/calibration/calibration.yaml" <<'PY'
import csv, json, re, sys
d = json.load(open(sys.argv[1]))
assert d["oracle"] is True and "ORACLE" in d["oracle_notice"] and d["controller"] == "oracle_stopper", d
shipped = re.search(r"train_b: \{open_units: (\d+)", open(sys.argv[3]).read()).group(1)  # the calibrated opening
assert d["params"]["open_units"] == shipped and d["ticks"] == 200, (d["params"], shipped)
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == 201 and all(r["oracle"] == "1" for r in rows)
assert rows[-1]["phase"] in ("slip", "stopped")
PY
"$slipsim" run "$stop" --controller timed_stopper --param close_after_s=0.5 --set experiment.duration_s=2 --json >"$tmp/timed.json"
check "a sensor-based run is not marked oracle" python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["oracle"] is False and "oracle_notice" not in d' "$tmp/timed.json"

# evaluate: the same results on 1 and 2 threads
"$slipsim" evaluate --controller oracle_stopper --objects object_6 --trials 2 --max-duration-s 4 --json -j 1 >"$tmp/e1.json" 2>/dev/null
check "evaluate exit 0" test $? -eq 0
"$slipsim" evaluate --controller oracle_stopper --objects object_6 --trials 2 --max-duration-s 4 --json -j 2 >"$tmp/e2.json" 2>/dev/null
check "evaluate independent of the thread count" python3 - "$tmp/e1.json" "$tmp/e2.json" "$root/assets/calibration/calibration.yaml" <<'PY'
import json, sys, yaml
a, b = (json.load(open(f)) for f in sys.argv[1:3])
calibrated = yaml.safe_load(open(sys.argv[3]))["openings"]["objects"]["object_6"]["open_units"]
ca, cb = a["objects"][0]["controllers"][0], b["objects"][0]["controllers"][0]
assert ca["offsets_deg"] == cb["offsets_deg"] and len(ca["offsets_deg"]) == 2, (ca, cb)
assert ca["oracle"] is True and a["objects"][0]["opening_units"] == calibrated
PY

# bench: a missing model is one line and exit 2; the same seeds give the same results (oracle, short)
expect_bad bench_missing_model "$tmp/none.pt: no such model file" bench --model "$tmp/none.pt"

# the learning commands: help from slipsim itself; train runs in slipsim_train (the one program with
# LibTorch), whose errors come back as one line and exit 2; a model of an older slipsim is refused
for sub in collect dataset-stats train analyze; do
  "$slipsim" "$sub" --help >"$tmp/help" 2>&1
  check "$sub --help" test $? -eq 0
done
# dataset-stats: its bins match numpy's histogram of the file's labels; bad files are one line
"$slipsim" collect --out "$tmp/two.h5" --demos 2 --objects train_a --open train_a=3 --quiet --json >/dev/null 2>&1
check "collect of two demos" test $? -eq 0
"$slipsim" dataset-stats --data "$tmp/two.h5" --bootstrap 50 --json >"$tmp/stats.json" 2>"$tmp/err"
check "dataset-stats exit 0 ($(tail -1 "$tmp/err"))" test $? -eq 0
check "dataset-stats agrees with numpy" /usr/bin/python3 - "$tmp/two.h5" "$tmp/stats.json" <<'PY'
import json, sys
import h5py, numpy as np
f, s = h5py.File(sys.argv[1], "r"), json.load(open(sys.argv[2]))
demos = list(f["demos"].values())
label = np.degrees(np.concatenate([g["label_angle"][:] for g in demos]))
truth = np.degrees(np.concatenate([g["true_angle"][:] for g in demos]))
edges = np.arange(13, 171)
assert s["demos"] == 2 and s["frames"] == len(label), s["frames"]
assert s["bins"]["label"]["counts"] == np.histogram(label, bins=edges)[0].tolist()
assert s["bins"]["truth"]["counts"] == np.histogram(truth, bins=edges)[0].tolist()
b = s["bins"]["label_bootstrap"]
assert b["resamples"] == 50 and b["least_q05"] <= b["least_median"] <= b["least_q95"]
(o,) = s["objects"]
assert o["object"] == "train_a" and o["demos"] == 2 and 1.0 < o["rotation_mean_s"] < 8.0, o
assert 0 < o["fastest_turn_deg_s"] < 1000
PY
expect_bad stats_missing_data "$tmp/none.h5" dataset-stats --data "$tmp/none.h5"
printf 'not hdf5' >"$tmp/junk.h5"
expect_bad stats_junk_data "$tmp/junk.h5" dataset-stats --data "$tmp/junk.h5"

"$slipsim" train --help >"$tmp/help" 2>&1
check "train --help lists its options" grep -q -- "--hidden" "$tmp/help"
check "train --help lists the inputs" grep -q -- "--input" "$tmp/help"
check "train --help lists the balancing cut" grep -q -- "--min-angle-deg" "$tmp/help"
"$slipsim" train --data "$tmp/none.h5" --out "$tmp/m.pt" --input pixels >"$tmp/out" 2>"$tmp/err"
check "train --input pixels: exit code 2" test $? -eq 2
check "train --input pixels: names the inputs" grep -qF "pixels not in {patch_moments,taxels}" "$tmp/err"
expect_bad train_missing_data "$tmp/none.h5" train --data "$tmp/none.h5" --out "$tmp/m.pt" --quiet
printf 'PK\003\004' >"$tmp/old.pt"
expect_bad run_old_model "no plain weight file $tmp/old.weights.json" run "$stop" --set "controller.params.model=$tmp/old.pt"
"$slipsim" bench --estimator oracle --duration-s 2 --json >"$tmp/b1.json" 2>/dev/null
check "bench exit 0" test $? -eq 0
"$slipsim" bench --estimator oracle --duration-s 2 --json >"$tmp/b2.json" 2>/dev/null
check "bench deterministic and complete" python3 - "$tmp/b1.json" "$tmp/b2.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
names = [e["experiment"] for e in a["experiments"]]
assert names == ["stop_train_b", "keep_orientation", "centrifugal"], names
for x, y in zip(a["experiments"], b["experiments"]):
    rx, ry = dict(x["results"]), dict(y["results"])
    for k in ("wall_time_s", "real_time_factor", "step_latency_p50_us", "step_latency_p99_us", "step_latency_max_us",
              "missed_deadlines"):  # wall-clock figures
        rx.pop(k, None); ry.pop(k, None)
    assert rx == ry, (rx, ry)
    assert x["real_time_factor"] > 0 and x["step_latency_p99_us"] >= x["step_latency_p50_us"] >= 0
    assert x["results"]["oracle"] is True
    assert x["missed_deadlines"]["total"] >= 0 and set(x["results"]["safety_filter"]) >= {"rate_limited_joints"}
PY

echo "cli: $passes passed, $fails failed"
test "$fails" -eq 0
