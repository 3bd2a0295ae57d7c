#!/usr/bin/env bash
# The main job behind `tools/run reproduce`. Today: the foundation and slip-physics parts of the
# paper's pipeline, results under out/reproduce/:
#   1. inspect the UR5 model, list the eight objects;
#   2. run scenes/basics/basics_arm_hold.yaml (the arm holding an object while it moves);
#   3. grid-search the opening of every object (SPEC: smallest of 0..15 units slipping past 90 deg in 7 s);
#   4. one free slip of each training object at its opening, with the 100 Hz tactile CSV.
# Later issues grow this into collect -> train -> analyze -> evaluate -> report.
set -euo pipefail
build_dir="$1"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/out/reproduce"
mkdir -p "$out"
slipsim="$build_dir/tools/slipsim/slipsim"
objects=(train_a train_b object_3 object_4 object_5 object_6 object_7 object_8)

echo "[reproduce] 1/4 inspect the UR5 and list the objects -> $out/ur5_inspect.json, objects.json"
"$slipsim" inspect "$root/assets/robots/ur5/ur5.urdf" --json > "$out/ur5_inspect.json"
"$slipsim" objects --json > "$out/objects.json"

echo "[reproduce] 2/4 scenes/basics/basics_arm_hold.yaml -> $out/basics_arm_hold.json"
"$slipsim" run "$root/scenes/basics/basics_arm_hold.yaml" --json > "$out/basics_arm_hold.json"

echo "[reproduce] 3/4 grid search of the opening, 8 objects (two at a time) -> $out/gridsearch_<id>.json"
for i in "${!objects[@]}"; do
  id="${objects[$i]}"
  "$slipsim" gridsearch --object "$id" --json > "$out/gridsearch_$id.json" 2>/dev/null &
  if (( i % 2 == 1 )); then wait; echo "[reproduce]     done ${objects[$((i - 1))]}, $id"; fi
done
wait

echo "[reproduce] 4/4 free slip of the training objects at their openings -> $out/slip_<id>.json, .csv"
for id in train_a train_b; do
  n=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['opening_units'])" "$out/gridsearch_$id.json")
  "$slipsim" slip --object "$id" --open "$n" --seconds 7 --json --csv "$out/slip_$id.csv" > "$out/slip_$id.json"
done

python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
print("\nobject     opening  t90 [s]  t180 [s]")
times = []
for id in ["train_a", "train_b", "object_3", "object_4", "object_5", "object_6", "object_7", "object_8"]:
    g = json.load(open(os.path.join(out, f"gridsearch_{id}.json")))
    f = lambda v: "never" if v is None else f"{v:.2f}"
    print(f"{id:<10} {str(g['opening_units']):>7}  {f(g['time_to_90_s']):>7}  {f(g['time_to_180_s']):>8}")
    if id.startswith("train") and g["time_to_180_s"] is not None:
        times.append(g["time_to_180_s"])
if times:
    print(f"training objects: mean time to 180 deg {sum(times) / len(times):.2f} s (paper: about 4 s)")
hold = json.load(open(os.path.join(out, "basics_arm_hold.json")))
print(f"arm hold scene: {hold['real_time_factor']:.1f}x real time, object turned "
      f"{hold['objects'][0]['rotation_in_grasp_deg']:.2f} deg in the grasp")
PY
echo "[reproduce] done; the DPM, controllers and report come with later issues"
