#!/usr/bin/env bash
# slipsim view under Xvfb: the window opens, N frames are drawn with the HUD, a screenshot is written
# and the viewer exits cleanly; without a display or with a bad scene it fails with one line, exit 2.
set -euo pipefail
slipsim="$1"
root="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# xvfb-run -a can race another Xvfb starting at the same moment for a display number: retry then
xvfb() {
  local i
  for i in 1 2 3; do
    if xvfb-run -a -s "-screen 0 1024x768x24" "$@"; then return 0; fi
    grep -q "cannot open a window" "$tmp/err" || return 1
    sleep 1
  done
  return 1
}

# 1. N frames, a screenshot, exit 0
xvfb "$slipsim" view "$root/scenes/stop/stop_train_b.yaml" --width 800 --height 600 \
  --frames 20 --screenshot "$tmp/shot.png" 2> "$tmp/err" || fail "view exited $?: $(cat "$tmp/err")"
grep -q "view: 20 frames" "$tmp/err" || fail "no frame summary: $(cat "$tmp/err")"
test -s "$tmp/shot.png" || fail "no screenshot"
# the PNG's IHDR holds the window's size (big-endian width and height at bytes 16..23)
size="$(od -An -tu1 -j16 -N8 "$tmp/shot.png" | tr -s ' ')"
[ "$size" = " 0 0 3 32 0 0 2 88" ] || fail "screenshot is not 800x600: $size"
# a scene with a HUD does not compress like a blank frame
[ "$(stat -c %s "$tmp/shot.png")" -gt 30000 ] || fail "screenshot looks blank"

# 2. a slip scene and a plain scene start too
xvfb "$slipsim" view "$root/scenes/slip/slip_train_b.yaml" --width 400 --height 300 --frames 3 2> "$tmp/err" ||
  fail "slip scene: $(cat "$tmp/err")"
xvfb "$slipsim" view "$root/scenes/basics/basics_arm_hold.yaml" --width 400 --height 300 --frames 3 2> "$tmp/err" ||
  fail "basics scene: $(cat "$tmp/err")"

# 3. no display: one line, exit 2
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$slipsim" view "$root/scenes/slip/slip_train_b.yaml" --frames 1 2> "$tmp/err"
code=$?
set -e
[ "$code" = 2 ] || fail "no display: exit $code"
grep -q "^error: display: cannot open a window" "$tmp/err" || fail "no display: $(cat "$tmp/err")"
[ "$(wc -l < "$tmp/err")" = 1 ] || fail "no display: more than one line"

# 4. a missing scene: exit 2 before any window
set +e
"$slipsim" view "$tmp/missing.yaml" --frames 1 2> "$tmp/err"
code=$?
set -e
[ "$code" = 2 ] || fail "missing scene: exit $code"
echo "view: ok"
