#!/usr/bin/env bash
# Benchmark code lives in bench/ (the facet_bench library in bench/lib), not in the host (issue 17,
# item 8): dependencies point one way, core <- graph <- passes <- host (app/) <- bench <- CLI.
# Usage: check-bench-layout.sh "LIB=LINK,LINK" ... (from tests/CMakeLists.txt: each library below
# bench and what it links). Prints each violation; exit 1 if there is any.
set -u
cd "$(dirname "$0")/.." || exit 2
bad=0
for f in app/bench* app/cmd_bench*; do
  [ -e "$f" ] && { echo "bench code in app/: $f (it belongs in bench/lib/)"; bad=1; }
done
# Only the command table (app/cli.cpp, which lists `facet bench`) may include bench headers.
while IFS= read -r hit; do
  case "$hit" in app/cli.cpp:*) continue ;; esac
  echo "includes bench code from below bench/: $hit"
  bad=1
done < <(grep -rnE '#include "bench/' app core graph passes)
for entry in "$@"; do
  lib=${entry%%=*}
  links=${entry#*=}
  case ",$links," in
    *",facet_bench,"* | *",facet_app,"*) echo "$lib links the bench library or the CLI: $links"; bad=1 ;;
  esac
done
[ "$bad" = 0 ] && echo "bench layout ok"
exit "$bad"
