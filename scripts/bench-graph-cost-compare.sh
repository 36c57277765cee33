#!/usr/bin/env bash
# The render graph's own cost, two builds side by side (issue 17: "graph compile and executor
# overhead per frame stay within 1.5x"): runs `facet bench`'s graph-cost part only (1280x720,
# compile median/min of 300, executor overhead median of 10 frames) for each binary, ROUNDS
# times alternating, and writes a table of the ranges over the rounds.
#
#   scripts/bench-graph-cost-compare.sh OLD_FACET NEW_FACET [ROUNDS] [OUT.md]
#   e.g. git worktree add /tmp/old 2b4af21 && (cd /tmp/old && cmake -B build -G Ninja \
#        -DCMAKE_BUILD_TYPE=Release && cmake --build build --target facet)
#        scripts/bench-graph-cost-compare.sh /tmp/old/build/bin/facet build/bin/facet 2
set -euo pipefail
old=${1:?old facet binary}
new=${2:?new facet binary}
rounds=${3:-2}
out=${4:-docs/bench/graph_cost_compare.md}
flags=(--no-sweep --no-scaling --no-stability --no-shadow-fit --no-floor --no-ibl --no-assets --no-plot)
work=$(mktemp -d)
for ((i = 1; i <= rounds; ++i)); do
  for v in old new; do
    bin=$old; [ "$v" = new ] && bin=$new
    "$bin" bench "${flags[@]}" --out "$work/${v}_$i" > "$work/${v}_$i.log" 2>&1
  done
done
/usr/bin/python3 - "$work" "$rounds" "$old" "$new" "$out" <<'PY'
import csv, sys, os, datetime
work, rounds, old, new, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
def rows(v):
    r = {}
    for i in range(1, rounds + 1):
        for row in csv.DictReader(open(os.path.join(work, f"{v}_{i}", "graph_cost.csv"))):
            r.setdefault(row["pipeline"], []).append(row)
    return r
o, n = rows("old"), rows("new")
def rng(xs): return f"{min(xs):.4g}–{max(xs):.4g}" if len(xs) > 1 else f"{xs[0]:.4g}"
lines = [f"# Graph cost, two builds ({datetime.date.today()}, {rounds} alternating rounds)", "",
         f"Made by `scripts/bench-graph-cost-compare.sh` (old: `{old}`, new: `{new}`), 1280×720.",
         "Compile: fastest of 300 compiles per round, µs. Executor: overhead beyond the passes' own",
         "work, median of 10 frames per round, ms. Ranges over the rounds; ratio = new / old of the",
         "smallest values.", "",
         "| pipeline | compile old µs | compile new µs | ratio | executor old ms | executor new ms | ratio |",
         "|---|---|---|---|---|---|---|"]
for p in o:
    if p not in n: continue
    co = [float(r["compile_us_min"]) for r in o[p]]; cn = [float(r["compile_us_min"]) for r in n[p]]
    eo = [float(r["executor_overhead_ms"]) for r in o[p]]; en = [float(r["executor_overhead_ms"]) for r in n[p]]
    lines.append(f"| {p} | {rng(co)} | {rng(cn)} | {min(cn)/min(co):.2f} | {rng(eo)} | {rng(en)} | {min(en)/min(eo):.2f} |")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
