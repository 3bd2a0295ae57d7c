#!/usr/bin/env bash
# The main job behind `tools/run reproduce`. Today: the foundation demo (inspect the robot and
# run scenes/basics/basics_arm_hold.yaml), results under out/reproduce/. Later issues grow this
# into the paper's whole pipeline (collect -> train -> analyze -> evaluate -> report).
set -euo pipefail
build_dir="$1"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/out/reproduce"
mkdir -p "$out"
slipsim="$build_dir/tools/slipsim/slipsim"

echo "[reproduce] 1/3 inspect the UR5 model -> $out/ur5_inspect.json"
"$slipsim" inspect "$root/assets/robots/ur5/ur5.urdf" --json > "$out/ur5_inspect.json"
echo "[reproduce] 2/3 list the eight objects -> $out/objects.json"
"$slipsim" objects --json > "$out/objects.json"
echo "[reproduce] 3/3 run scenes/basics/basics_arm_hold.yaml -> $out/basics_arm_hold.json"
"$slipsim" run "$root/scenes/basics/basics_arm_hold.yaml" --json > "$out/basics_arm_hold.json"
"$slipsim" run "$root/scenes/basics/basics_arm_hold.yaml"
echo "[reproduce] done: the foundation demo ran; the paper pipeline (DPM training, evaluation, report) is not built yet"
