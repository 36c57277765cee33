#!/usr/bin/env bash
# Soak test: long runs whose resident memory, threads, file descriptors and live GL objects must
# stay flat after a warm-up.   scripts/soak.sh [FRAMES]   (default 5000)
#   1. `facet render --frames FRAMES` headless, sampled from outside (/proc/PID) every 0.5 s;
#   2. `facet view --frames FRAMES/10` in a window under Xvfb, sampled the same way;
#   3. test_stability's soak cases in-process: FRAMES frames and 200 hot reloads (half into a
#      broken pipeline) with live GL objects counted by GL itself (tests/stability/gl_census.h).
# Prints the figures and writes every sample to out/soak/*.csv. Exits non-zero when a run fails
# or memory grows more than FACET_SOAK_BUDGET_MIB (default 8) after the warm-up (first 20%).
#
# Uses an existing Release build (FACET_SOAK_BUILD, default build/: bash scripts/setup.sh).
# Not for sanitizer builds: ASan's quarantine keeps freed memory resident on purpose.
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-5000}
build=${FACET_SOAK_BUILD:-build}
budget=${FACET_SOAK_BUDGET_MIB:-8}
size=${FACET_SOAK_SIZE:-256x256}
# Extra flags for facet render / view. Two 2048² shadow maps per frame are most of a frame's cost
# on llvmpipe and hold no state that could leak differently, so the soak uses 256² (as the
# in-process soak test does). FACET_SOAK_ARGS= (empty) soaks the pipeline as shipped.
read -r -a extra <<< "${FACET_SOAK_ARGS---set shadow.resolution=256}"
out=out/soak
mkdir -p "$out"
facet="$build/bin/facet"
[ -x "$facet" ] || { echo "soak: $facet not built (bash scripts/setup.sh)" >&2; exit 2; }
status=0

# sample PID CSV: VmRSS (MiB), threads, open fds, every 0.5 s while PID lives.
sample() {
  local pid=$1 csv=$2 t=0 t0
  t0=$(date +%s.%N)
  echo "t_s,rss_mib,threads,fds" > "$csv"
  while kill -0 "$pid" 2>/dev/null; do
    t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')  # real time
    local rss thr fds
    rss=$(awk '/^VmRSS:/ {printf "%.1f", $2 / 1024}' "/proc/$pid/status" 2>/dev/null) || break
    thr=$(awk '/^Threads:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || break
    # (|| true: the process may end between the checks; with pipefail that ls would end the script)
    fds=$( (ls "/proc/$pid/fd" 2>/dev/null || true) | wc -l)
    [ -n "$rss" ] && echo "$t,$rss,$thr,$fds" >> "$csv"
    sleep 0.5
  done
}

# verdict NAME CSV: figures, and failure when memory grows after the warm-up.
verdict() {
  python3 - "$1" "$2" "$budget" <<'PY'
import csv, sys
name, path, budget = sys.argv[1], sys.argv[2], float(sys.argv[3])
rows = [r for r in csv.DictReader(open(path))]
if len(rows) < 5:
    print(f"soak {name}: too few samples ({len(rows)}): run longer"); sys.exit(0)
rss = [float(r["rss_mib"]) for r in rows]
thr = [int(r["threads"]) for r in rows]
fds = [int(r["fds"]) for r in rows]
warm = max(1, len(rows) // 5)
base, peak_after = rss[warm], max(rss[warm:])
growth = peak_after - base
print(f"soak {name}: {len(rows)} samples over {rows[-1]['t_s']} s; RSS start {rss[0]:.1f} MiB, "
      f"after warm-up {base:.1f}, end {rss[-1]:.1f}, peak after warm-up {peak_after:.1f} "
      f"(growth {growth:+.1f} MiB, budget {budget}); threads {thr[warm]}..{max(thr[warm:])}; "
      f"fds {fds[warm]}..{max(fds[warm:])}")
bad = growth > budget or max(thr[warm:]) > thr[warm] or max(fds[warm:]) > fds[warm]
sys.exit(1 if bad else 0)
PY
}

echo "soak: 1/3 facet render --frames $frames --size $size ${extra[*]}"
"$facet" render --frames "$frames" --size "$size" "${extra[@]}" --out "$out/render.png" --stats "$out/render-stats.json" \
  > "$out/render.log" 2>&1 &
pid=$!
sample "$pid" "$out/render.csv"
wait "$pid" || { echo "soak: facet render failed:"; cat "$out/render.log"; status=1; }
verdict render "$out/render.csv" || status=1

if command -v xvfb-run >/dev/null; then
  wframes=$(( frames / 10 > 50 ? frames / 10 : 50 ))
  echo "soak: 2/3 facet view --frames $wframes under Xvfb"
  xvfb-run -a -s "-screen 0 1024x768x24" "$facet" view --frames "$wframes" --size "$size" "${extra[@]}" --no-vsync \
    > "$out/view.log" 2>&1 &
  pid=$!
  sleep 1
  vpid=$(pgrep -P "$pid" -f "bin/facet view" | head -1 || true)
  [ -n "$vpid" ] || vpid=$(pgrep -n -f "$facet view --frames $wframes" || true)
  [ -n "$vpid" ] && sample "$vpid" "$out/view.csv"
  wait "$pid" || { echo "soak: facet view failed:"; cat "$out/view.log"; status=1; }
  [ -n "$vpid" ] && { verdict view "$out/view.csv" || status=1; }
else
  echo "soak: 2/3 skipped (no xvfb-run: apt-get install xvfb xauth)"
fi

stab="$build/bin/test_stability"
if [ -x "$stab" ]; then
  echo "soak: 3/3 in-process: $frames frames, 200 reloads (GL object census)"
  rm -f "$out/inprocess.csv"
  FACET_SOAK_FRAMES=$frames FACET_SOAK_RELOADS=200 FACET_SOAK_LOG="$out/inprocess.csv" \
    "$stab" --test-case="soak:*" --success=false 2>&1 | tee "$out/inprocess.log" | grep -E "soak|frames|reloads|FAIL|ERROR|passed|failed" || true
  grep -q "Status: SUCCESS" "$out/inprocess.log" || status=1
else
  echo "soak: 3/3 skipped ($stab not built)"
  status=1
fi

[ $status -eq 0 ] && echo "soak: flat" || echo "soak: FAILED (see $out/)"
exit $status
