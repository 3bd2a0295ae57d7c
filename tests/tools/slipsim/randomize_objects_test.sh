#!/usr/bin/env bash
# `slipsim randomize-objects`: a pool from the shipped spec (one URDF per line, the same bytes for
# the same seed, JSON with the draws); a bad spec gives one line naming the file and exit code 2.
set -uo pipefail
slipsim="$1"
root="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then :; else echo "FAIL: $name"; fails=$((fails + 1)); fi
}
spec="$root/assets/randomization/default.yaml"

"$slipsim" randomize-objects --spec "$spec" --count 3 --seed 4 --out "$tmp/a" >"$tmp/out" 2>"$tmp/err"
check "pool: exit 0" test $? -eq 0
check "pool: three lines" test "$(wc -l <"$tmp/out")" -eq 3
while read -r urdf; do check "pool: $urdf exists" test -f "$urdf"; done <"$tmp/out"
"$slipsim" randomize-objects --spec "$spec" --count 3 --seed 4 --out "$tmp/b" >/dev/null 2>&1
check "pool: same bytes for the same seed" diff -r "$tmp/a" "$tmp/b"
"$slipsim" randomize-objects --spec "$spec" --count 2 --seed 4 --out "$tmp/c" --json >"$tmp/json" 2>&1
check "json: parses with the draws" python3 -c "
import json, sys
d = json.load(open('$tmp/json'))
assert len(d) == 2 and 'object_mass_kg' in d[0]['draws'] and d[0]['urdf'].endswith('.urdf'), d"
first=$(head -1 "$tmp/out")
"$slipsim" inspect "$first" >/dev/null 2>&1
check "inspect loads a generated object" test $? -eq 0

printf 'format: slipsim-randomization-1\nobject:\n  mass_kg: [0.3, 0.1]\n' >"$tmp/bad.yaml"
"$slipsim" randomize-objects --spec "$tmp/bad.yaml" --out "$tmp/d" >"$tmp/out" 2>"$tmp/err"
rc=$?
check "bad spec: exit 2 (got $rc)" test "$rc" -eq 2
check "bad spec: one line" test "$(wc -l <"$tmp/err")" -eq 1
check "bad spec: names the file, line and key" grep -qF "$tmp/bad.yaml:3: key 'mass_kg'" "$tmp/err"
check "bad spec: stdout empty" test ! -s "$tmp/out"
"$slipsim" randomize-objects --spec "$tmp/none.yaml" --out "$tmp/d" >/dev/null 2>"$tmp/err"
check "missing spec: exit 2" test $? -eq 2

if ((fails > 0)); then echo "$fails checks failed"; exit 1; fi
echo "randomize-objects: all checks passed"
