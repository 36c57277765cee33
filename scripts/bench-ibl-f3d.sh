#!/usr/bin/env bash
# The one-time cost of image-based lighting, Facet against F3D (Debian's f3d 1.3.1, VTK 9.1), run
# the same way on the same machine: each tool renders DamagedHelmet once to a 640x360 PNG and
# exits, without and with an HDR environment; the difference is what the environment costs
# (decode + precompute + skybox). Facet also runs with a warm disk cache. Both on Mesa llvmpipe:
# Facet through headless EGL, F3D through xvfb-run (its start-up is in both of its columns).
# Writes docs/bench/ibl_f3d.csv (or $OUT) and prints the medians.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
assets=${ASSETS:-../shared/assets}
out=${OUT:-docs/bench/ibl_f3d.csv}
repeats=${REPEATS:-3}
model="$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb"
cache=$(mktemp -d)
tmp=$(mktemp -d)
trap 'rm -rf "$cache" "$tmp"' EXIT
export XDG_CACHE_HOME="$cache"

# run LABEL HDR CMD...: one timed run → a CSV row (wall, user, sys seconds)
run() {
  local label=$1 hdr=$2
  shift 2
  /usr/bin/time -f "%e,%U,%S" -o "$tmp/time" "$@" >"$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
  echo "$label,$hdr,$r,$(cat "$tmp/time")" >>"$out"
}

echo "tool_mode,hdr,repeat,wall_s,user_s,sys_s" >"$out"
for r in $(seq "$repeats"); do
  run facet_plain - "$facet" render --size 640x360 --scene "$model" --out "$tmp/f.png"
  run f3d_plain - xvfb-run -a f3d --dry-run --resolution=640,360 --output="$tmp/g.png" "$model"
  for hdr in "$assets"/hdri/*.hdr; do
    name=$(basename "$hdr")
    run facet_env_cold "$name" "$facet" render --size 640x360 --scene "$model" --env "$hdr" --no-cache --out "$tmp/f.png"
    run facet_env_cached "$name" "$facet" render --size 640x360 --scene "$model" --env "$hdr" --out "$tmp/f.png"
    run f3d_hdri "$name" xvfb-run -a f3d --dry-run --resolution=640,360 --hdri="$hdr" --output="$tmp/g.png" "$model"
  done
done
echo "wrote $out"
/usr/bin/python3 - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {}
for r in rows:
    by.setdefault(r["tool_mode"], []).append(r)
print(f"{'run':18} {'n':>3} {'wall s (median)':>16} {'user+sys s (median)':>20}")
for k, v in by.items():
    wall = statistics.median(float(x["wall_s"]) for x in v)
    cpu = statistics.median(float(x["user_s"]) + float(x["sys_s"]) for x in v)
    print(f"{k:18} {len(v):3} {wall:16.2f} {cpu:20.2f}")
PY
