#!/usr/bin/env bash
# Builds the libFuzzer targets of the hardware protocols with clang (-fsanitize=fuzzer,address,undefined)
# and runs each for a number of executions from a fixed seed:
#   rtde_fuzzer      tests/hardware/ur/rtde_fuzz.cpp             (RTDE re-framer and decoders)
#   modbus_fuzzer    tests/hardware/robotiq/modbus_fuzz.cpp      (Modbus RTU server side)
#   fingertip_fuzzer tests/hardware/fingertips/fingertip_fuzz.cpp (TSF-85 stream)
# Usage: tools/fuzz.sh [--runs N] [--out DIR] [--only NAME] [--build-only] [--keep-corpus]
# Each run starts from an empty corpus (reproducible: the same seed, the same inputs) unless
# --keep-corpus, which grows DIR/NAME.corpus across runs.
# Exit: 0 every run clean, 1 a fuzzer found a crash (its reproducer is in DIR), 2 bad usage,
# 77 no clang with libFuzzer on this machine (Debian: clang-14 libclang-rt-14-dev).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
runs=100000 out=$root/build/fuzz only="" build_only=0 keep=0
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --keep-corpus) keep=1; shift ;;
    *) echo "fuzz.sh: unknown option $1 (--runs N, --out DIR, --only NAME, --build-only)" >&2; exit 2 ;;
  esac
done
clang=""
for c in clang++-14 clang++; do command -v "$c" > /dev/null && { clang=$c; break; }; done
[ -n "$clang" ] || { echo "fuzz.sh: no clang++ (install clang-14 and libclang-rt-14-dev)"; exit 77; }
mkdir -p "$out"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$out/probe.cpp"
"$clang" -fsanitize=fuzzer "$out/probe.cpp" -o "$out/probe" 2> /dev/null ||
  { echo "fuzz.sh: $clang cannot link libFuzzer (install libclang-rt-14-dev)"; exit 77; }

# name: the fuzz target, then the library sources it exercises
declare -A sources=(
  [rtde_fuzzer]="tests/hardware/ur/rtde_fuzz.cpp engine/hardware/ur/rtde_protocol.cpp engine/hardware/ur/rtde_field_table.cpp"
  [modbus_fuzzer]="tests/hardware/robotiq/modbus_fuzz.cpp engine/hardware/robotiq/modbus_rtu_frame.cpp
    engine/hardware/robotiq/gripper_register_bank.cpp engine/hardware/robotiq/robotiq_register_codec.cpp"
  [fingertip_fuzzer]="tests/hardware/fingertips/fingertip_fuzz.cpp engine/hardware/fingertips/fingertip_protocol.cpp"
)
status=0
for name in rtde_fuzzer modbus_fuzzer fingertip_fuzzer; do
  [ -z "$only" ] || [ "$only" = "$name" ] || continue
  files=()
  for f in ${sources[$name]}; do files+=("$root/$f"); done
  # rebuild when a source or a header of the project is newer than the binary
  if [ ! -x "$out/$name" ] || [ -n "$(find "${files[@]}" "$root/engine" -newer "$out/$name" -name '*.[ch]*' -print -quit)" ]; then
    echo "fuzz.sh: building $name"
    "$clang" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -I"$root" -isystem /usr/include/eigen3 "${files[@]}" -o "$out/$name" ||
      { echo "fuzz.sh: $name did not build"; exit 1; }
  fi
  [ "$build_only" -eq 0 ] || continue
  [ "$keep" -eq 1 ] || rm -rf "$out/$name.corpus"
  mkdir -p "$out/$name.corpus"
  log=$out/$name.log
  (cd "$out" && "./$name" -seed=1 -runs="$runs" -max_len=4096 -artifact_prefix="$out/$name-" "$name.corpus" > "$log" 2>&1)
  rc=$?
  done_line=$(grep -E "^Done [0-9]+ runs" "$log" | tail -1)
  if [ $rc -ne 0 ]; then
    echo "fuzz.sh: $name FAILED (exit $rc), see $log"; grep -E "ERROR|SUMMARY" "$log" | head -3; status=1
  else
    echo "fuzz.sh: $name: ${done_line:-no summary} (corpus $(ls "$out/$name.corpus" | wc -l) inputs)"
  fi
done
exit $status
