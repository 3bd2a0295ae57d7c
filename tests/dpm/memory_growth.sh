# Sourced by the streaming-memory tests: calc (awk arithmetic, one decimal) and the verdict on two peak RSS
# figures.
#   check_memory_growth WHAT SMALL LARGE PEAK_SMALL PEAK_LARGE FRAMES WHOLE_LOAD_BYTES_PER_FRAME LIMIT_MIB
# prints the growth next to what loading the extra demos whole would add, and exits 1 above the limit.

calc() { awk "BEGIN { printf \"%.1f\", $1 }"; }

check_memory_growth() {
  local what="$1" small="$2" large="$3" a="$4" b="$5" frames="$6" per_frame="$7" limit_mib="$8"
  local growth_mib full_load_mib
  growth_mib=$(calc "($b - $a) / 1048576")
  full_load_mib=$(calc "($large - $small) * $frames * $per_frame / 1048576")
  echo "peak RSS grew by $growth_mib MiB from $small to $large demos (limit $limit_mib MiB; a whole load would add ~$full_load_mib MiB)" >&2
  if awk "BEGIN { exit !($growth_mib > $limit_mib) }"; then
    echo "FAIL: $what memory grows with the number of demonstrations" >&2
    exit 1
  fi
}
