#!/usr/bin/env bash
# slipsim render headless (EGL, llvmpipe without a GPU): PNG frames, a strip, an MP4 when ffmpeg is
# there, JSON; bad options exit 2 with one line.
set -euo pipefail
slipsim="$1"
root="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$slipsim" render "$root/scenes/slip/slip_train_b.yaml" --out "$tmp/a" --seconds 0.5 --fps 10 --width 320 --height 240 \
  --frames-strip 3 --json > "$tmp/a.json" 2> "$tmp/err" || fail "render exited $?: $(cat "$tmp/err")"
frames=$(ls "$tmp/a"/frame_*.png | wc -l)
# 2.5 s simulated (0.5 s of slip after the grasp procedure) at 10 fps, frame 0 included
[ "$frames" = 26 ] || fail "expected 26 frames, got $frames"
test -s "$tmp/a/strip.png" || fail "no strip"
grep -q '"frames": 26' "$tmp/a.json" || fail "JSON: $(cat "$tmp/a.json")"
grep -q 'EGL' "$tmp/a.json" || fail "not rendered through EGL: $(grep renderer "$tmp/a.json")"
if command -v ffmpeg > /dev/null; then
  test -s "$tmp/a/slip_train_b.mp4" || fail "ffmpeg is installed but no MP4"
fi
# without ffmpeg on PATH: no MP4, a note, still exit 0
env PATH=/nonexistent "$slipsim" render "$root/scenes/slip/slip_train_b.yaml" --out "$tmp/b" --seconds 0.1 --fps 5 \
  --width 160 --height 120 --no-png --json > "$tmp/b.json" 2> /dev/null || fail "render without ffmpeg failed"
grep -q '"video_note": "ffmpeg not found' "$tmp/b.json" || fail "no note about ffmpeg: $(cat "$tmp/b.json")"

# bad input: exit 2, one line
for args in "--backend vulkan" "--camera upside_down" "--fps 0" "--out-dir-unwritable"; do
  out="$tmp/c"
  if [ "$args" = "--out-dir-unwritable" ]; then out=/proc/slipsim_no_such_folder; args=""; fi
  set +e
  # shellcheck disable=SC2086
  "$slipsim" render "$root/scenes/slip/slip_train_b.yaml" --out "$out" --seconds 0.1 $args 2> "$tmp/err" > /dev/null
  code=$?
  set -e
  [ "$code" = 2 ] || fail "$args $out: exit $code"
  [ "$(wc -l < "$tmp/err")" = 1 ] || fail "$args $out: $(cat "$tmp/err")"
done
echo "render: ok"
