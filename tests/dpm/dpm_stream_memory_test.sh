#!/usr/bin/env bash
# Training memory does not grow with the number of demonstrations: slipsim_train streams the file (the
# index in memory, each demo read once for its examples). Writes two synthetic files, SMALL and LARGE
# demos of FRAMES frames, trains one epoch on each (a small network) and compares the peak RSS that
# slipsim_train reports. Loading the extra LARGE - SMALL demos whole would add their frames and their
# feature table (~370 bytes per frame); the limit allows the index (8 bytes per frame) with a wide margin.
#   dpm_stream_memory_test.sh GENERATOR SLIPSIM_TRAIN SMALL LARGE FRAMES LIMIT_MIB [KEEP_DIR]
# The same script measures a big file (README "Datasets and the DPM"): e.g. SMALL=2000 LARGE=20000 FRAMES=700.
set -euo pipefail
# shellcheck source=tests/dpm/memory_growth.sh
source "$(dirname "$0")/memory_growth.sh"
gen="$1" train="$2" small="$3" large="$4" frames="$5" limit_mib="$6"
keep=0
if [[ $# -ge 7 ]]; then dir="$7" keep=1; else dir="$(mktemp -d)"; trap 'rm -rf "$dir"' EXIT; fi
mkdir -p "$dir"

peak_of() {  # demos -> prints "peak_rss_bytes seconds_per_epoch data_seconds"
  local n="$1" f="$dir/synthetic_$1.h5"
  local t0 t1
  t0=$(date +%s.%N)
  "$gen" "$f" "$n" "$frames" 7
  t1=$(date +%s.%N)
  "$train" train --data "$f" --out "$dir/model_$n.pt" --epochs 1 --hidden 8 --dense1 16 --dense2 8 --threads 1 \
    --json --quiet > "$dir/train_$n.json"
  local json
  json="$(tr -d ' \n' < "$dir/train_$n.json")"
  local peak per data
  peak="$(grep -o '"peak_rss_bytes":[0-9.e+]*' <<< "$json" | cut -d: -f2)"
  per="$(grep -o '"seconds_per_epoch":[0-9.e+-]*' <<< "$json" | head -1 | cut -d: -f2)"
  data="$(grep -o '"data_seconds":[0-9.e+-]*' <<< "$json" | head -1 | cut -d: -f2)"
  if [[ -z "$peak" || -z "$per" || -z "$data" ]]; then
    echo "FAIL: $train --json printed no peak_rss_bytes, seconds_per_epoch or data_seconds" >&2
    exit 1
  fi
  echo "$n demos x ~$frames frames: file $(du -m "$f" | cut -f1) MiB (written in $(calc "$t1 - $t0") s)," \
    "peak RSS $(calc "$peak / 1048576") MiB, examples read in ${data} s, ${per} s per epoch" >&2
  (( keep )) || rm -f "$f"
  echo "$peak"
}

a="$(peak_of "$small")"
b="$(peak_of "$large")"
check_memory_growth training "$small" "$large" "$a" "$b" "$frames" 370 "$limit_mib"
