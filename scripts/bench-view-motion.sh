#!/usr/bin/env bash
# `facet view` while the camera orbits (--spin 3 degrees a frame) against a still camera's full
# frames, for the built-in scene and DamagedHelmet at 1280x720 under Xvfb: the moving-camera
# policy (app/motion_policy.h) on (default --motion-target 66) and off (--motion-target 0).
# Writes docs/bench/view_motion.md (the closing line of each run: frames, resolution, medians).
# FRAMES=20 by default; the first frame (shader compilation) is not timed.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
frames=${FRAMES:-20}
helmet=${HELMET:-../shared/assets/damaged_helmet/glTF/DamagedHelmet.gltf}
out=docs/bench/view_motion.md
{
  echo "# facet view: orbiting with and without the moving-camera policy"
  echo
  echo "\`scripts/bench-view-motion.sh\`, $(date -u +%Y-%m-%d), 1280x720, $frames frames, --spin 3,"
  echo "$(nproc) cores, $(glxinfo -B 2>/dev/null | grep -m1 'OpenGL renderer' | sed 's/.*: //' || echo 'GL renderer unknown')."
  echo
  echo "| scene | policy | closing line of \`facet view\` |"
  echo "|---|---|---|"
  for scene in builtin helmet; do
    scene_args=()
    [ "$scene" = helmet ] && scene_args=(--scene "$helmet")
    for policy in on off; do
      extra=()
      [ "$policy" = off ] && extra=(--motion-target 0)
      line=$(xvfb-run -a -s "-screen 0 1920x1080x24" "$facet" view "${scene_args[@]}" --size 1280x720 \
               --frames "$frames" --spin 3 --no-panel "${extra[@]}" 2>/dev/null | tail -1)
      echo "| $scene | $policy | $line |"
    done
  done
} > "$out"
cat "$out"
