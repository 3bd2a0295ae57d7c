#!/usr/bin/env bash
# Scale-out end to end (README "Scaling out"): `collect` of 64 demonstrations and `evaluate` give the
# same bytes (sha256) as the plain threaded run under `mpirun -np 1`, `-np 2` and `-np 4 --oversubscribe`,
# as a job array (--blocks, then --merge) and after a killed run resumed with --resume; a block of
# another seed, a missing block, a truncated block and a resume after an object's files changed are
# one line naming the file, exit 2, and nothing merged.
# Usage: sharded_run_test.sh SLIPSIM SOURCE_DIR
set -u
SLIPSIM=$1 SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# Open MPI refuses root without these (CI runs as root); shared memory without single-copy (containers)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
failures=0
check() {
  local what=$1
  shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; failures=$((failures + 1)); fi
}
sha() { sha256sum "$1" | cut -d' ' -f1; }
# one line on stderr naming the file, exit 2, no output written
expect_error() {
  local what=$1 file=$2 out=$3
  shift 3
  "$@" > /dev/null 2> "$TMP/err"
  local rc=$?
  check "$what: exit 2 (got $rc)" test $rc -eq 2
  check "$what: one line" test "$(grep -c . "$TMP/err")" -eq 1
  check "$what: names $file ($(head -c 300 "$TMP/err"))" grep -qF "$file" "$TMP/err"
  check "$what: nothing merged" test ! -e "$out"
}

collect=(collect --demos 64 --open train_a=3,train_b=5 --max-seconds 1.5 --block-size 8 --quiet)
"$SLIPSIM" "${collect[@]}" --out "$TMP/plain.h5" --keep-blocks > /dev/null || { echo "FAIL plain collect"; exit 1; }
ref=$(sha "$TMP/plain.h5")
check "the plain run keeps its blocks (--keep-blocks)" test -f "$TMP/plain.h5.blocks/demos_00007.h5"
for np in 1 2 4; do
  mpirun -np $np --oversubscribe "$SLIPSIM" "${collect[@]}" --out "$TMP/np$np.h5" > "$TMP/np$np.log" 2>&1
  check "collect under mpirun -np $np: exit 0" test $? -eq 0
  check "collect under mpirun -np $np: the same bytes" test "$(sha "$TMP/np$np.h5" 2> /dev/null)" = "$ref"
  check "collect under mpirun -np $np: its blocks are removed" test ! -e "$TMP/np$np.h5.blocks"
done
"$SLIPSIM" "${collect[@]}" --out "$TMP/threads1.h5" --jobs 1 > /dev/null
check "collect on 1 thread: the same bytes" test "$(sha "$TMP/threads1.h5")" = "$ref"

# a job array: two tasks of four blocks each, then the merge
"$SLIPSIM" "${collect[@]}" --out "$TMP/array.h5" --blocks 0-3 > /dev/null &&
  "$SLIPSIM" "${collect[@]}" --out "$TMP/array.h5" --blocks 4,5,6,7 > /dev/null
check "job-array tasks merge nothing" test ! -e "$TMP/array.h5"
"$SLIPSIM" "${collect[@]}" --out "$TMP/array.h5" --merge > /dev/null
check "job array + merge: the same bytes" test "$(sha "$TMP/array.h5" 2> /dev/null)" = "$ref"

# a run killed after some blocks, then resumed
setsid mpirun -np 2 --oversubscribe "$SLIPSIM" "${collect[@]}" --out "$TMP/killed.h5" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do
  [[ $(ls "$TMP/killed.h5.blocks"/demos_*.h5 2> /dev/null | wc -l) -ge 2 ]] && break
  sleep 0.1
done
kill -KILL -- -$pid 2> /dev/null
wait $pid 2> /dev/null
left=$(ls "$TMP/killed.h5.blocks"/demos_*.h5 2> /dev/null | wc -l)
check "the killed run left whole blocks ($left of 8)" test "$left" -ge 2 -a "$left" -lt 8
check "the killed run wrote no output" test ! -e "$TMP/killed.h5"
expect_error "a fresh run over a killed run's blocks" "killed.h5.blocks" "$TMP/killed.h5" "$SLIPSIM" "${collect[@]}" --out "$TMP/killed.h5"
"$SLIPSIM" "${collect[@]}" --out "$TMP/killed.h5" --resume > "$TMP/resume.log" 2>&1
check "resume: exit 0" test $? -eq 0
check "resume: the same bytes" test "$(sha "$TMP/killed.h5" 2> /dev/null)" = "$ref"

# bad blocks: the plain run's kept blocks, spoiled three ways, merged
spoil() { rm -rf "$TMP/bad.h5.blocks" "$TMP/bad.h5"; cp -r "$TMP/plain.h5.blocks" "$TMP/bad.h5.blocks"; }
spoil
"$SLIPSIM" "${collect[@]}" --seed 2 --out "$TMP/seed2.h5" --blocks 3 > /dev/null
cp "$TMP/seed2.h5.blocks/demos_00003.h5" "$TMP/bad.h5.blocks/demos_00003.h5"
expect_error "a block of another seed" "demos_00003.h5" "$TMP/bad.h5" "$SLIPSIM" "${collect[@]}" --out "$TMP/bad.h5" --merge
check "the other seed is named" grep -q "seed" "$TMP/err"
spoil
rm "$TMP/bad.h5.blocks/demos_00005.h5"
expect_error "a missing block" "demos_00005.h5" "$TMP/bad.h5" "$SLIPSIM" "${collect[@]}" --out "$TMP/bad.h5" --merge
spoil
truncate -s 3000 "$TMP/bad.h5.blocks/demos_00002.h5"
expect_error "a truncated block" "demos_00002.h5" "$TMP/bad.h5" "$SLIPSIM" "${collect[@]}" --out "$TMP/bad.h5" --merge
spoil
expect_error "a block folder of other settings" "manifest.json" "$TMP/bad.h5" "$SLIPSIM" "${collect[@]}" --seed 3 --out "$TMP/bad.h5" --resume

# the objects' files are part of the run's settings: a sidecar edited between a task and the resume
cp -r "$SRC/assets/objects/train_b" "$TMP/own"
own=(collect --demos 8 --objects "$TMP/own/train_b.urdf" --open "$TMP/own/train_b.urdf=5" --max-seconds 1.5 --block-size 4 --quiet)
"$SLIPSIM" "${own[@]}" --out "$TMP/own.h5" --blocks 0 > /dev/null 2>&1
check "a job-array task on an object of one's own: its block" test -f "$TMP/own.h5.blocks/demos_00000.h5"
sed -i 's/lateral_friction: [0-9.]*/lateral_friction: 0.61/' "$TMP/own/train_b.contact.yaml"
expect_error "a resume after the object's sidecar changed" "manifest.json" "$TMP/own.h5" "$SLIPSIM" "${own[@]}" --out "$TMP/own.h5" --resume
check "the changed object files are named" grep -q "model_files_digest" "$TMP/err"

# a randomized collect: the generated pool is shared by the processes, the bytes are the plain run's
sed 's/^pool_size: .*/pool_size: 3/' "$SRC/assets/randomization/default.yaml" > "$TMP/spec.yaml"
randomized=(collect --demos 8 --randomize "$TMP/spec.yaml" --max-seconds 1.5 --block-size 4 --quiet)
# (the demos name their objects by path: both runs share one pool folder, which also tests the sharing)
randomized+=(--pool-dir "$TMP/pool")
"$SLIPSIM" "${randomized[@]}" --out "$TMP/rand_plain.h5" > /dev/null 2>&1
check "randomized collect: exit 0" test -f "$TMP/rand_plain.h5"
mpirun -np 2 --oversubscribe "$SLIPSIM" "${randomized[@]}" --out "$TMP/rand_np2.h5" > /dev/null 2>&1
check "randomized collect under mpirun -np 2: the same bytes" \
  test "$(sha "$TMP/rand_np2.h5" 2> /dev/null)" = "$(sha "$TMP/rand_plain.h5")"
check "the pool has its objects" test "$(ls -d "$TMP"/pool/rand_* | wc -l)" -eq 3

# a hyper-parameter sweep of train: the same results and models for any process count
printf 'hidden: [8, 16]\n' > "$TMP/sweep.yaml"
sweep=(train --data "$TMP/plain.h5" --sweep "$TMP/sweep.yaml" --epochs 2 --dense1 16 --dense2 8 --quiet)
"$SLIPSIM" "${sweep[@]}" --out "$TMP/sweep_plain.json" > /dev/null 2> "$TMP/sweep.err"
check "train --sweep: exit 0 ($(tail -1 "$TMP/sweep.err"))" test -f "$TMP/sweep_plain.json"
mpirun -np 2 --oversubscribe "$SLIPSIM" "${sweep[@]}" --out "$TMP/sweep_np2.json" > /dev/null 2>&1
check "train --sweep under mpirun -np 2: the same results" \
  test "$(sed 's/sweep_np2/sweep_plain/g' "$TMP/sweep_np2.json" | sha256sum)" = "$(sha256sum < "$TMP/sweep_plain.json")"
check "train --sweep under mpirun -np 2: every model written" test -f "$TMP/sweep_np2.json.models/config_0001.pt"

# evaluate: the results file, the same bytes for any process count
evaluate=(evaluate --objects train_a --trials 4 --controller oracle_stopper --baselines --max-duration-s 8 --block-size 3)
"$SLIPSIM" "${evaluate[@]}" --out "$TMP/eval_plain.json" > /dev/null 2>&1 || { echo "FAIL plain evaluate"; exit 1; }
eref=$(sha "$TMP/eval_plain.json")
check "the results hold no timings" bash -c "! grep -q wall_time '$TMP/eval_plain.json'"
for np in 1 2 4; do
  mpirun -np $np --oversubscribe "$SLIPSIM" "${evaluate[@]}" --out "$TMP/eval_np$np.json" > "$TMP/eval_np$np.log" 2>&1
  check "evaluate under mpirun -np $np: the same bytes" test "$(sha "$TMP/eval_np$np.json" 2> /dev/null)" = "$eref"
done
"$SLIPSIM" "${evaluate[@]}" --out "$TMP/eval_array.json" --blocks 0 > /dev/null 2>&1 &&
  "$SLIPSIM" "${evaluate[@]}" --out "$TMP/eval_array.json" --blocks 1-3 > /dev/null 2>&1 &&
  "$SLIPSIM" "${evaluate[@]}" --out "$TMP/eval_array.json" --merge > /dev/null 2>&1
check "evaluate as a job array: the same bytes" test "$(sha "$TMP/eval_array.json" 2> /dev/null)" = "$eref"

[[ $failures -eq 0 ]] && echo "all passed" || echo "$failures failed"
exit $((failures > 0))
