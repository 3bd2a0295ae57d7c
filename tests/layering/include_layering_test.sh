#!/usr/bin/env bash
# The include layering: nothing under controllers/ and engine/core/ (and nothing in the DPM's inference
# library) includes, directly or through the repository's own headers, engine/sim, engine/scenario,
# the DPM's learning headers, Bullet, LibTorch or HDF5.
#   include_layering_test.sh ROOT "LEARNING_HEADERS" "EXTRA_FILES"
# ROOT: the tree to check; LEARNING_HEADERS: repository paths of the learning libraries' headers;
# EXTRA_FILES: more repository paths to check (the inference library's sources). Prints every
# forbidden include with the chain that reaches it; exit 1 if there is one.
set -uo pipefail
root="$1"
read -r -a learning <<< "${2:-}"
read -r -a extra <<< "${3:-}"
cd "$root" || { echo "include_layering_test: no folder $root"; exit 2; }

forbidden_dirs='^engine/(sim|scenario)/'
# Bullet (bt*.h, Bullet*/, LinearMath/), LibTorch (torch/, ATen/, c10/, caffe2/), HDF5 (hdf5*.h, H5*.h)
forbidden_libs='^(bt[A-Z][A-Za-z0-9_]*\.h|Bullet[A-Za-z0-9]*/|LinearMath/|torch/|ATen/|c10/|caffe2/|hdf5[A-Za-z0-9_]*\.h|H5[A-Za-z0-9_]*\.h)'
declare -A seen learning_set
for h in "${learning[@]}"; do learning_set[$h]=1; done
violations=0

# visit FILE CHAIN: checks FILE's includes, then follows the repository's own headers
visit() {
  local file="$1" chain="$2" target
  [[ -n "${seen[$file]:-}" ]] && return
  seen[$file]=1
  while IFS= read -r target; do
    local why=""
    if [[ "$target" =~ $forbidden_dirs ]]; then why="the simulator or the scenarios"
    elif [[ -n "${learning_set[$target]:-}" ]]; then why="the DPM's learning side"
    elif [[ "$target" =~ $forbidden_libs ]]; then why="Bullet, LibTorch or HDF5"
    fi
    if [[ -n "$why" ]]; then
      echo "forbidden include ($why): $chain -> $target"
      violations=$((violations + 1))
    elif [[ -f "$target" ]]; then
      visit "$target" "$chain -> $target"
    fi
  done < <(sed -nE 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]+)[>"].*/\1/p' "$file")
}

files=()
for dir in controllers engine/core; do
  [[ -d "$dir" ]] || { echo "include_layering_test: $root has no $dir/"; exit 2; }
  while IFS= read -r f; do files+=("$f"); done < <(find "$dir" -type f \( -name '*.h' -o -name '*.cpp' \) | sort)
done
files+=("${extra[@]}")
for f in "${files[@]}"; do
  [[ -f "$f" ]] || { echo "include_layering_test: no file $f"; exit 2; }
  visit "$f" "$f"
done
echo "checked ${#seen[@]} files reached from ${#files[@]} under controllers/, engine/core/ and the inference library: $violations forbidden includes"
((violations == 0))
