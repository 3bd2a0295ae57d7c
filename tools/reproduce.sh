#!/usr/bin/env bash
# The main job behind `tools/run reproduce`: the paper's whole pipeline, then one report.
#   1. the models: inspect the UR5, list the eight objects
#   2. grid-search every object's opening (the paper's rule: the smallest of 0..15 units at which
#      the object slips past 90 deg within 7 s)
#   3. collect 200 demonstrations of the training objects (HDF5), then count their label samples per
#      1 deg bin and time their slips (dataset_stats.json)
#   4. train the DPM (LibTorch): model.pt and the plain weight file model.weights.json that inference reads
#   5. analyze it on the test split (MC dropout, Fig. 5-7)
#   6. sweep the dpm_stopper's lookahead l = 0..19 on the training objects, then write the
#      calibration (the openings of step 2 and the chosen l) to out/reproduce/calibration.yaml;
#      every later step reads it ($SLIPSIM_CALIBRATION)
#   7. evaluate the stopping experiment on all eight objects (DPM, oracle and timed baselines; Fig. 8)
#   8. train the paper's input (the raw taxels) on the same data, stop at 90 deg on all eight objects
#   9. the dynamic experiments (keep orientation, centrifugal) with that model, and the headless benchmark
#  10. frame strips of each experiment (headless EGL)
#  11. the report: out/report/index.html
# Results go to out/reproduce/. A step whose inputs (its command line, the slipsim binary and the
# files it reads) are unchanged since its last successful run is reused: its stamp file holds the
# inputs' hash. REPRODUCE_FORCE=1 reruns everything.
set -euo pipefail
build_dir="$1"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/out/reproduce"
report="$root/out/report"
stamps="$out/.stamps"
mkdir -p "$out" "$report" "$stamps"
slipsim="$build_dir/tools/slipsim/slipsim"
slipsim_train="$build_dir/tools/slipsim/slipsim_train"   # what `slipsim train` runs
py=/usr/bin/python3   # Debian's python3 with matplotlib (tools/debian-packages.txt)
seed="${REPRODUCE_SEED:-1}"
demos="${REPRODUCE_DEMOS:-200}"
trials="${REPRODUCE_TRIALS:-10}"
jobs="${SLIP_JOBS:-$(nproc)}"
objects=(train_a train_b object_3 object_4 object_5 object_6 object_7 object_8)
total=11
calibration="$out/calibration.yaml"
t_start=$(date +%s)

say() { printf '[reproduce] %s\n' "$*" >&2; }

# hash of a step's inputs: its name and command line, the binaries, and every input file's content
inputs_hash() {
  local name="$1"; shift
  local -a files=("$@")
  {
    echo "$name"
    sha256sum "$slipsim" "$slipsim_train" | cut -d' ' -f1
    for f in "${files[@]}"; do
      if [[ -d "$f" ]]; then find "$f" -type f -print0 | sort -z | xargs -0 sha256sum
      elif [[ -f "$f" ]]; then sha256sum "$f"
      else echo "missing $f"; fi
    done
  } | sha256sum | cut -d' ' -f1
}

# step N TITLE NAME "input files" -- command...: runs the command unless its stamp matches
step() {
  local n="$1" title="$2" name="$3" files="$4"; shift 5
  local -a file_list
  read -r -a file_list <<< "$files"
  local h
  h=$(inputs_hash "$name $*" "${file_list[@]}")
  if [[ "${REPRODUCE_FORCE:-0}" != 1 && -f "$stamps/$name" && "$(cat "$stamps/$name")" == "$h" ]]; then
    say "$n/$total $title: unchanged, reused"
    return 0
  fi
  say "$n/$total $title"
  local t0
  t0=$(date +%s)
  rm -f "$stamps/$name"
  "$@"
  echo "$h" > "$stamps/$name"
  echo "$(( $(date +%s) - t0 ))" > "$stamps/$name.seconds"
  say "      $title: $(( $(date +%s) - t0 )) s"
}

models() {
  "$slipsim" inspect "$root/assets/robots/ur5/ur5.urdf" --json > "$out/ur5_inspect.json"
  "$slipsim" objects --json > "$out/objects.json"
}

gridsearch() {
  mkdir -p "$out/gridsearch"
  local running=0
  for id in "${objects[@]}"; do
    "$slipsim" gridsearch --object "$id" --json > "$out/gridsearch/$id.json" &
    running=$((running + 1))
    if (( running >= jobs )); then wait -n; running=$((running - 1)); fi
  done
  wait
}

opening_of() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['opening_units'])" "$out/gridsearch/$1.json"
}

collect() {
  # the openings step 2 found (collect would otherwise grid-search them again); the step reruns whole,
  # so blocks an interrupted earlier run left go first (a fresh collect refuses them)
  rm -rf "$out/dataset.h5.blocks"
  "$slipsim" collect --out "$out/dataset.h5" --demos "$demos" --objects train_a,train_b --seed "$seed" \
    --open "train_a=$(opening_of train_a),train_b=$(opening_of train_b)" --jobs "$jobs" --json \
    > "$out/collect.json"
  "$slipsim" dataset-stats --data "$out/dataset.h5" --seed "$seed" --json > "$out/dataset_stats.json"
}

train() {
  "$slipsim" train --data "$out/dataset.h5" --out "$out/model.pt" --seed "$seed" --json > "$out/training.json"
}

analyze() {
  rm -rf "$out/analysis"
  "$slipsim" analyze --model "$out/model.pt" --data "$out/dataset.h5" --out "$out/analysis" --passes 500
}

# the lookahead is chosen on the training objects only, so the other six stay unseen
calibrate() {
  mkdir -p "$out/evaluation"
  "$slipsim" evaluate --model "$out/model.pt" --objects train_a,train_b --trials 3 --target-deg 90 \
    --lookahead-sweep --seed "$seed" --jobs "$jobs" --json > "$out/evaluation/lookahead_sweep.json"
  "$py" "$root/tools/write_calibration.py" --gridsearch "$out/gridsearch" \
    --sweep "$out/evaluation/lookahead_sweep.json" --seed "$seed" --root "$root" --out "$calibration" > /dev/null
}

evaluate() {
  mkdir -p "$out/evaluation"
  "$slipsim" evaluate --model "$out/model.pt" --objects all --trials "$trials" --target-deg 90 \
    --baselines --seed "$seed" --jobs "$jobs" --json > "$out/evaluation/stopping.json"
  # the training objects at the paper's other targets
  for target in 45 135; do
    "$slipsim" evaluate --model "$out/model.pt" --objects train_a,train_b --trials "$trials" --target-deg "$target" \
      --seed "$seed" --jobs "$jobs" --json > "$out/evaluation/stopping_$target.json"
  done
}

# the same dataset, seed and calibration with the paper's own input (the raw taxels), stopping at 90 deg
paper_input() {
  mkdir -p "$out/paper_input"
  "$slipsim" train --data "$out/dataset.h5" --out "$out/paper_input/model.pt" --input taxels --seed "$seed" --quiet \
    --json > "$out/paper_input/training.json"
  "$slipsim" evaluate --model "$out/paper_input/model.pt" --objects all --trials "$trials" --target-deg 90 \
    --seed "$seed" --jobs "$jobs" --json > "$out/paper_input/stopping.json"
}

# the dynamic experiments turn Training B, a training object, through the low angles of the hold, which
# the paper's input reads more sharply on the training objects (test split, step 19 at 20 / 40 deg); the
# patch moments are the default for the stopping experiment, six of whose objects the DPM never saw
dynamic() {
  mkdir -p "$out/dynamic"
  for scene in "$root"/scenes/dynamic/*.yaml; do
    local stem
    stem=$(basename "$scene" .yaml)
    "$slipsim" run "$scene" --set "controller.params.model=$out/paper_input/model.pt" --json \
      --csv "$out/dynamic/$stem.csv" > "$out/dynamic/$stem.json"
  done
  "$slipsim" bench --model "$out/model.pt" --json > "$out/bench.json"
}

strips() {
  mkdir -p "$out/strips"
  local scene stem model
  for scene in "$root/scenes/stop/stop_train_b.yaml" "$root"/scenes/dynamic/*.yaml; do
    stem=$(basename "$scene" .yaml)
    model="$out/model.pt"
    [[ "$scene" == */dynamic/* ]] && model="$out/paper_input/model.pt"
    "$slipsim" render "$scene" --set "controller.params.model=$model" --out "$out/strips/$stem" \
      --fps 10 --width 640 --height 480 --frames-strip 6 > /dev/null
  done
}

make_report() {
  "$py" "$root/tools/report/make_report.py" --results "$out" --out "$report" --slipsim "$slipsim" \
    --seed "$seed" --root "$root"
}

step 1 "inspect the UR5, list the objects" models "$root/assets" -- models
step 2 "grid search of the opening, 8 objects" gridsearch "$root/assets/objects" -- gridsearch
step 3 "collect $demos demonstrations (seed $seed)" collect "$root/assets $out/gridsearch" -- collect
step 4 "train the DPM" train "$out/dataset.h5" -- train
step 5 "analyze the DPM on the test split (500 MC passes)" analyze "$out/model.weights.json $out/dataset.h5" -- analyze
step 6 "lookahead sweep on the training objects, the calibration file" calibrate \
  "$out/model.weights.json $out/gridsearch $root/assets/objects $root/tools/write_calibration.py" -- calibrate
export SLIPSIM_CALIBRATION="$calibration"
step 7 "evaluate stopping at 90 deg, 8 objects x $trials trials, baselines; 45 and 135 deg" evaluate \
  "$out/model.weights.json $calibration $root/assets/objects" -- evaluate
step 8 "the paper's input (raw taxels): train, stop at 90 deg on 8 objects" paper_input \
  "$out/dataset.h5 $calibration $root/assets/objects" -- paper_input
step 9 "dynamic experiments (the paper's input) and the headless benchmark" dynamic \
  "$out/model.weights.json $out/paper_input/model.weights.json $calibration $root/scenes" -- dynamic
step 10 "frame strips of the experiments (headless EGL)" strips \
  "$out/model.weights.json $out/paper_input/model.weights.json $calibration $root/scenes $root/assets" -- strips
say "11/$total report"
make_report
say "done in $(( $(date +%s) - t_start )) s: $report/index.html"
