#!/usr/bin/env bash
# The dynamic libraries a program links (its ELF NEEDED entries, readelf -d):
#   needed_libraries_test.sh EXE forbid REGEX   none may match REGEX (case-insensitive); with ldd, nor
#                                               may any library loaded through them
#   needed_libraries_test.sh EXE require REGEX  one must match
set -uo pipefail
exe="$1" mode="$2" regex="$3"
[[ -x "$exe" ]] || { echo "needed_libraries_test: no program $exe"; exit 2; }
needed=$(readelf -d "$exe" | sed -nE 's/.*\(NEEDED\).*\[(.*)\].*/\1/p')
[[ -n "$needed" ]] || { echo "needed_libraries_test: $exe has no NEEDED entries (not a dynamic ELF program?)"; exit 2; }
echo "$(basename "$exe") NEEDED: $(echo $needed)"
case "$mode" in
  forbid)
    bad=$(grep -iE "$regex" <<< "$needed")
    if command -v ldd > /dev/null; then
      bad+=$(ldd "$exe" | awk '{print $1}' | grep -iE "$regex" | sed 's/^/ (loaded through another library) /')
    fi
    if [[ -n "$bad" ]]; then echo "FAIL: $(basename "$exe") links $(echo $bad)"; exit 1; fi
    echo "ok: nothing matches $regex" ;;
  require)
    grep -qiE "$regex" <<< "$needed" || { echo "FAIL: no NEEDED entry matches $regex"; exit 1; }
    echo "ok: links $(grep -iE "$regex" <<< "$needed" | tr '\n' ' ')" ;;
  *) echo "needed_libraries_test: mode is forbid or require"; exit 2 ;;
esac
