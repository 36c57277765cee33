#!/usr/bin/env bash
# Time to first image, Facet against F3D (Debian's f3d), side by side on this machine:
#   plain: facet render --scene DamagedHelmet.gltf --size 1280x720 (default pipeline: two shadow
#          maps + 4x MSAA)  vs  f3d DamagedHelmet.gltf --output=x.png --resolution=1280,720 -t
#   env:   the same with --env HDR and a warm IBL cache  vs  f3d ... --hdri=HDR
#   batch: N models in one `facet render --scene-list` against N separate facet processes
# F3D draws through GLX on an Xvfb server that this script starts first and keeps running (its
# start-up is not in F3D's figures); Facet renders headless through EGL. Both on Mesa llvmpipe.
# The runs alternate (facet, f3d, facet, ...) so that a shared machine's load drifts evenly over
# both; each run is timed by /usr/bin/time (wall, user+sys CPU, peak RSS). With Debian's
# hyperfine installed it also measures the plain pair with `hyperfine` (HYPERFINE=0 skips).
# Writes docs/bench/ttfi.csv and the results part of docs/bench/ttfi.md (between its markers;
# or $OUT_DIR) and prints the summary.
#   REPEATS=7 scripts/bench-vs-f3d.sh
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
assets=${ASSETS:-../shared/assets}
out_dir=${OUT_DIR:-docs/bench}
repeats=${REPEATS:-5}
model=${MODEL:-$assets/damaged_helmet/glTF/DamagedHelmet.gltf}
hdrs=("$assets"/hdri/*.hdr)
hdr=${HDR:-${hdrs[0]}}
command -v f3d >/dev/null || { echo "f3d not found: apt-get install f3d" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "Xvfb not found: apt-get install xvfb" >&2; exit 2; }
[ -f "$model" ] || { echo "$model: not found (ASSETS=...)" >&2; exit 2; }
tmp=$(mktemp -d)
export XDG_CACHE_HOME="$tmp/cache"  # Facet's IBL cache: warmed below, never the user's

# An Xvfb of our own on a free display number; stopped (by its pid) on exit.
display=99
while [ -e "/tmp/.X$display-lock" ] || [ -e "/tmp/.X11-unix/X$display" ]; do display=$((display + 1)); done
Xvfb ":$display" -screen 0 1920x1080x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null || true; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$display" ] && break; sleep 0.1; done
[ -e "/tmp/.X11-unix/X$display" ] || { cat "$tmp/xvfb.log"; echo "Xvfb did not start" >&2; exit 1; }

f3d_version=$(DISPLAY=":$display" f3d --version 2>&1 | sed -n 1p)
facet_version="$("$facet" --version 2>/dev/null | sed -n 1p) ($(git rev-parse --short HEAD))"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')
echo "$f3d_version; $facet_version; $(nproc) cores ($cpu); load $(cut -d' ' -f1-3 /proc/loadavg)"

csv="$out_dir/ttfi.csv"
mkdir -p "$out_dir"
echo "case,tool,repeat,wall_s,cpu_s,max_rss_kib" >"$csv"

# run CASE TOOL CMD...: one timed run → a CSV row
run() {
  local case=$1 tool=$2
  shift 2
  /usr/bin/time -f "%e %U %S %M" -o "$tmp/time" "$@" >"$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
  read -r wall user sys rss <"$tmp/time"
  echo "$case,$tool,$r,$wall,$(echo "$user + $sys" | bc),$rss" | tee -a "$csv"
}
facet_plain=("$facet" render --scene "$model" --size 1280x720 --out "$tmp/facet.png")
f3d_plain=(env DISPLAY=":$display" f3d "$model" --output="$tmp/f3d.png" --resolution=1280,720 -t)

# Warm-up (not recorded): page cache for both, and Facet's IBL cache for this HDR.
r=0
"${facet_plain[@]}" --env "$hdr" >/dev/null 2>&1
"${f3d_plain[@]}" >/dev/null 2>&1

# The batch: the helmet, then other textured models; every one also run alone.
batch_models=("$(realpath "$model")")
for m in gltf_tests/Avocado/glTF/Avocado.gltf gltf_tests/WaterBottle/glTF/WaterBottle.gltf \
         gltf_khronos_more/BoomBoxWithAxes/BoomBoxWithAxes.gltf gltf_khronos_more/Duck/Duck.gltf \
         damaged_helmet/glTF-Binary/DamagedHelmet.glb; do
  [ -f "$assets/$m" ] && batch_models+=("$(realpath "$assets/$m")")
done
printf '%s\n' "${batch_models[@]}" >"$tmp/models.txt"

for r in $(seq "$repeats"); do
  run plain facet "${facet_plain[@]}"
  run plain f3d "${f3d_plain[@]}"
  run env_warm facet "${facet_plain[@]}" --env "$hdr"
  run env f3d "${f3d_plain[@]}" --hdri="$hdr"
  # Batch: one process for all models, then each alone (the sum is what N processes cost).
  run batch facet_one_process "$facet" render --scene-list "$tmp/models.txt" \
    --size 1280x720 --out "$tmp/batch/{index}_{name}.png"
  grep -o 'render [0-9]*/[0-9]*[^:]*: [0-9]* ms' "$tmp/log" | sed 's/^render \([0-9]*\)\/.*: \([0-9]*\) ms$/\1 \2/' |
    while read -r k ms; do echo "batch_model,facet_in_batch_$k,$r,$(echo "scale=3; $ms / 1000" | bc),," >>"$csv"; done
  k=0
  for m in "${batch_models[@]}"; do
    k=$((k + 1))
    run batch_model "facet_alone_$k" "$facet" render --scene "$m" --size 1280x720 --out "$tmp/alone.png"
  done
done

if [ "${HYPERFINE:-1}" != 0 ] && command -v hyperfine >/dev/null; then
  hyperfine --runs "$repeats" --warmup 1 --export-json "$tmp/hf.json" \
    -n facet "${facet_plain[*]}" -n f3d "${f3d_plain[*]}" >"$tmp/hf.log" 2>&1 || cat "$tmp/hf.log"
fi

python3 - "$csv" "$out_dir/ttfi.md" "$tmp/hf.json" "$f3d_version" "$facet_version" \
  "$(nproc) cores ($cpu)" "$(basename "$model")" "$(basename "$hdr")" "${#batch_models[@]}" "$repeats" <<'PY'
import csv, json, os, statistics as st, sys
path, md_path, hf_path, f3d_v, facet_v, machine, model, hdr, n_models, repeats = sys.argv[1:11]
rows = list(csv.DictReader(open(path)))
def vals(case, tool, key):
    return [float(r[key]) for r in rows if r["case"] == case and r["tool"] == tool and r[key]]
def med(case, tool, key):
    v = vals(case, tool, key)
    return st.median(v) if v else float("nan")
def spread(case, tool, key):
    v = vals(case, tool, key)
    return f"{min(v):.2f}–{max(v):.2f}" if v else "-"
out = []
out.append(f"| run | tool | wall s (median) | wall min–max | CPU s (median) | peak RSS MiB (median) |")
out.append("|---|---|---|---|---|---|")
pairs = [("plain", "facet"), ("plain", "f3d"), ("env_warm", "facet"), ("env", "f3d")]
for case, tool in pairs:
    out.append(f"| {case} | {tool} | {med(case, tool, 'wall_s'):.2f} | {spread(case, tool, 'wall_s')} | "
               f"{med(case, tool, 'cpu_s'):.2f} | {med(case, tool, 'max_rss_kib') / 1024:.0f} |")
def verdict(ratio, goal):
    return f"{ratio:.2f}× ({'met' if ratio <= goal else f'missed: {ratio / goal:.2f}× the goal'})"
w = med("plain", "facet", "wall_s") / med("plain", "f3d", "wall_s")
m = med("plain", "facet", "max_rss_kib") / med("plain", "f3d", "max_rss_kib")
e = med("env_warm", "facet", "wall_s") / med("env", "f3d", "wall_s")
c = med("plain", "facet", "cpu_s") / med("plain", "f3d", "cpu_s")
goals = ["", "| goal (issue 20) | Facet / F3D | verdict |", "|---|---|---|",
         f"| wall ≤ 0.5× | {w:.2f}× | {verdict(w, 0.5)} |",
         f"| peak RSS ≤ 0.7× | {m:.2f}× | {verdict(m, 0.7)} |",
         f"| `--env` warm wall ≤ 0.3× `f3d --hdri` | {e:.2f}× | {verdict(e, 0.3)} |",
         f"| (CPU time, not a goal: load-independent) | {c:.2f}× | |"]
hf = []
if os.path.exists(hf_path):
    res = json.load(open(hf_path))["results"]
    hf = ["", "hyperfine (plain pair, same machine, after the runs above):", "",
          "| command | mean s | median s | min–max s |", "|---|---|---|---|"]
    for x in res:
        hf.append(f"| {x['command']} | {x['mean']:.2f} ± {x['stddev']:.2f} | {x['median']:.2f} | "
                  f"{x['min']:.2f}–{x['max']:.2f} |")
# Batch: per-model time inside one process against the same model alone.
n = int(n_models)
b = ["", f"Batch: {n} models (the helmet first, then Avocado, WaterBottle, BoomBoxWithAxes, Duck, "
     "the helmet as GLB) at 1280×720:", "",
     "| model # | alone: process wall s | in one process: its share s | saved |", "|---|---|---|---|"]
alone_sum = in_sum = 0.0
for k in range(1, n + 1):
    a = med("batch_model", f"facet_alone_{k}", "wall_s")
    i = med("batch_model", f"facet_in_batch_{k}", "wall_s")
    b.append(f"| {k} | {a:.2f} | {i:.2f} | {a - i:.2f} |")
    if k > 1:
        alone_sum += a
        in_sum += i
one = med("batch", "facet_one_process", "wall_s")
b.append("")
b.append(f"One process for all {n}: {one:.2f} s wall (median), {med('batch', 'facet_one_process', 'max_rss_kib') / 1024:.0f} MiB peak; "
         f"{n} processes: {sum(med('batch_model', f'facet_alone_{k}', 'wall_s') for k in range(1, n + 1)):.2f} s. "
         f"Per model after the first: {in_sum / max(n - 1, 1):.2f} s in the batch against "
         f"{alone_sum / max(n - 1, 1):.2f} s as its own process ({in_sum / alone_sum:.2f}×).")
head = [f"Measured by `scripts/bench-vs-f3d.sh` (REPEATS={repeats}, runs alternating): {facet_v} against "
        f"{f3d_v}; {machine}, Mesa llvmpipe for both (Facet headless EGL, F3D on the script's own Xvfb). "
        f"Model {model}, 1280×720; Facet's default pipeline (two 2048² shadow maps, 4× MSAA, PBR "
        f"Neutral); F3D `--output=x.png --resolution=1280,720 -t` (no shadows, no MSAA); env: "
        f"`--env {hdr}` with a warm cache against `f3d --hdri={hdr}`. Raw runs: `ttfi.csv`.", ""]
text = "\n".join(head + out + goals + hf + b) + "\n"
# Only the part between the markers is generated: the analysis around it is written by people.
begin, end = "<!-- results: scripts/bench-vs-f3d.sh writes this part -->", "<!-- end of results -->"
old = open(md_path).read() if os.path.exists(md_path) else f"# Time to first image\n\n{begin}\n{end}\n"
if begin not in old or end not in old:
    old = old.rstrip("\n") + f"\n\n{begin}\n{end}\n"
pre, rest = old.split(begin, 1)
post = rest.split(end, 1)[1]
open(md_path, "w").write(pre + begin + "\n" + text + end + post)
print(text)
PY
echo "wrote $csv and $out_dir/ttfi.md"
