#!/usr/bin/env bash
# Analysis memory does not grow with the number of demonstrations: slipsim analyze streams the file (the
# index in memory, each demo read once for the windows it analyzes). Writes two synthetic files, SMALL and
# LARGE demos of FRAMES frames, trains a small model on SMALL (one epoch), analyzes the balanced windows of
# each file (--split all, a bounded number of windows whatever the file holds) and compares the peak RSS
# that `slipsim analyze --json` reports. Loading the extra LARGE - SMALL demos whole adds about 180 bytes
# per frame (the analyze that read its file whole grew by 158 MiB from 2,000 to 8,000 demos of 150 frames);
# the limit allows the index (8 bytes per frame) with a wide margin.
#   dpm_analyze_memory_test.sh GENERATOR SLIPSIM_TRAIN SLIPSIM SMALL LARGE FRAMES LIMIT_MIB
set -euo pipefail
# shellcheck source=tests/dpm/memory_growth.sh
source "$(dirname "$0")/memory_growth.sh"
gen="$1" train="$2" slipsim="$3" small="$4" large="$5" frames="$6" limit_mib="$7"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

"$gen" "$dir/small.h5" "$small" "$frames" 7
"$gen" "$dir/large.h5" "$large" "$frames" 8
"$train" train --data "$dir/small.h5" --out "$dir/model.pt" --epochs 1 --hidden 8 --dense1 16 --dense2 8 \
  --threads 1 --json --quiet > /dev/null

peak_of() {  # file -> prints peak_rss_bytes
  local f="$1" json peak
  json="$("$slipsim" analyze --model "$dir/model.pt" --data "$f" --out "$dir/analysis_$(basename "$f" .h5)" \
    --split all --passes 2 --no-plots --json --quiet | tr -d ' \n')"
  peak="$(grep -o '"peak_rss_bytes":[0-9.e+]*' <<< "$json" | cut -d: -f2)"
  if [[ -z "$peak" ]]; then
    echo "FAIL: slipsim analyze --json printed no peak_rss_bytes" >&2
    exit 1
  fi
  echo "$(basename "$f"): file $(du -m "$f" | cut -f1) MiB, analysis peak RSS $(calc "$peak / 1048576") MiB" >&2
  echo "$peak"
}

a="$(peak_of "$dir/small.h5")"
b="$(peak_of "$dir/large.h5")"
check_memory_growth analysis "$small" "$large" "$a" "$b" "$frames" 180 "$limit_mib"
