#!/usr/bin/env bash
# Programs across processes: Facet builds its programs once per process (each pass keeps its
# variants, and a new plan reuses passes by name and type); across processes it relies on Mesa's
# on-disk shader cache, which keeps the compiled (LLVM) shaders keyed by their source. This
# measures `facet render` of DamagedHelmet at 1280x720 (default pipeline: shadows + 4x MSAA)
# with an empty cache directory against a warm one, REPEATS times alternating, and writes
# docs/bench/shader_cache.md (medians with min-max, wall and user CPU seconds).
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
repeats=${REPEATS:-5}
helmet=${HELMET:-../shared/assets/damaged_helmet/glTF/DamagedHelmet.gltf}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # $1 = cache dir; prints "wall user"
  /usr/bin/time -f "%e %U" -o "$tmp/t" env MESA_SHADER_CACHE_DIR="$1" "$facet" render --scene "$helmet" \
    --size 1280x720 --out "$tmp/x.png" >/dev/null 2>&1
  cat "$tmp/t"
}
run "$tmp/warm" >/dev/null  # fill the warm cache
: > "$tmp/cold.txt"; : > "$tmp/warm.txt"
for i in $(seq "$repeats"); do
  rm -rf "$tmp/cold"
  run "$tmp/cold" >> "$tmp/cold.txt"
  run "$tmp/warm" >> "$tmp/warm.txt"
done
stats() { python3 -c "
import statistics,sys
rows=[list(map(float,l.split())) for l in open('$1') if l.strip()]
for k,name in ((0,'wall'),(1,'user CPU')):
    v=[r[k] for r in rows]; print(f'{name} {statistics.median(v):.2f} s ({min(v):.2f}-{max(v):.2f})', end='; ' if k==0 else '')
"; }
out=docs/bench/shader_cache.md
{
  echo "# Mesa's on-disk shader cache: facet render, cold against warm"
  echo
  echo "\`scripts/bench-shader-cache.sh\`, $(date -u +%Y-%m-%d), DamagedHelmet 1280x720, default pipeline,"
  echo "$repeats runs each, alternating; medians (min-max)."
  echo
  echo "| cache | $(printf 'result') |"
  echo "|---|---|"
  echo "| empty (every program compiled) | $(stats "$tmp/cold.txt") |"
  echo "| warm (programs read back) | $(stats "$tmp/warm.txt") |"
} > "$out"
cat "$out"
