#!/usr/bin/env bash
# Runs one libFuzzer target for a while:  scripts/fuzz.sh TARGET SECONDS
#                      or reproduces:     scripts/fuzz.sh TARGET FILE...
# TARGET: fuzz_pipeline | fuzz_scene | fuzz_image (the `fuzz_` may be left out).
#
# Configures build-fuzz (clang, -DFACET_FUZZ=ON: ASan + UBSan + coverage), builds the target and
# runs it on a working copy of fuzz/corpus/<target>/ kept in build-fuzz/corpus/<target>/ (so the
# repository is never written, and local runs keep what they learned), with the target's
# dictionary. Exits non-zero when the fuzzer finds a crash, a leak, a hang (> FACET_FUZZ_TIMEOUT
# seconds on one input) or runs out of memory; the input is left in build-fuzz/artifacts/<target>/
# and its path printed. Each run appends a row to the committed docs/fuzz-runs.csv (date, target,
# seconds, executions, crashes found, kind, commit: the README's and docs/hardening.md's fuzz
# tables are generated from it by scripts/fuzz_table.py) and a line to build-fuzz/fuzz-runs.log,
# and its output is kept in build-fuzz/logs/.
#
# Environment: FACET_FUZZ_NICE (default 10), FACET_FUZZ_TIMEOUT (per input, default 10 s),
# FACET_FUZZ_BUILD (build dir, default build-fuzz), FACET_FUZZ_ARGS (extra libFuzzer flags),
# FACET_FUZZ_KIND (the CSV's kind: local, the default, or ci: scripts/test-hardening.sh's 60 s
# runs, which the tables do not count in the seconds), FACET_FUZZ_RECORD=0 (no CSV row).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

usage() { echo "usage: scripts/fuzz.sh fuzz_pipeline|fuzz_scene|fuzz_image SECONDS|FILE..." >&2; exit 2; }
[ $# -ge 2 ] || usage
target=$1; shift
case "$target" in fuzz_*) ;; *) target="fuzz_$target" ;; esac
case "$target" in
  fuzz_pipeline) dict=fuzz/pipeline.dict; max_len=65536 ;;
  fuzz_scene)    dict=fuzz/scene.dict;    max_len=65536 ;;
  fuzz_image)    dict=fuzz/image.dict;    max_len=65536 ;;
  *) usage ;;
esac

build=${FACET_FUZZ_BUILD:-build-fuzz}
nice_level=${FACET_FUZZ_NICE:-10}
timeout_s=${FACET_FUZZ_TIMEOUT:-10}

command -v clang >/dev/null && command -v clang++ >/dev/null ||
  { echo "fuzz.sh: clang not found (scripts/install-deps.sh installs clang + libclang-rt-14-dev)" >&2; exit 2; }

if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFACET_FUZZ=ON -DFACET_BUILD_TESTS=OFF "${FACET_UNITY_FLAG:--DFACET_UNITY=ON}" >/dev/null
fi
jobs=${FACET_FUZZ_BUILD_JOBS:-$(nproc)}
nice -n "$nice_level" cmake --build "$build" --target "$target" --parallel "$jobs"
bin="$build/bin/$target"

# Sanitizer options for both modes. LSan: our code leaks nothing; see scripts/sanitizers/README.md for what is suppressed and why.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/sanitizers/lsan.supp:print_suppressions=0}

# Reproduce mode: run the given inputs once each (exit non-zero if one crashes).
if [ ! -z "${1:-}" ] && ! [[ "$1" =~ ^[0-9]+$ ]]; then
  exec "$bin" -rss_limit_mb=4096 -timeout="$timeout_s" "$@"
fi
seconds=$1

corpus="$build/corpus/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$corpus" "$artifacts"
cp -n fuzz/corpus/"$target"/* "$corpus"/ 2>/dev/null || true
dict_args=()
[ -f "$dict" ] && dict_args=(-dict="$dict")


mkdir -p "$build/logs"
log="$build/logs/$target-$(date -u +%Y%m%dT%H%M%SZ).log"
echo "fuzz.sh: $target for ${seconds}s (corpus $corpus, artifacts $artifacts, log $log)"
start=$(date +%s)
started=$(date -u +%FT%H:%MZ)
set +e
# shellcheck disable=SC2086
nice -n "$nice_level" "$bin" "$corpus" "${dict_args[@]}" -max_total_time="$seconds" \
  -timeout="$timeout_s" -rss_limit_mb=2560 -max_len="$max_len" -print_final_stats=1 \
  -artifact_prefix="$artifacts/" ${FACET_FUZZ_ARGS:-} 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
elapsed=$(( $(date +%s) - start ))
result=ok; [ $rc -eq 0 ] || result="FAILED rc=$rc"
# libFuzzer's final stats: how many inputs were run (the README's fuzz table sums these).
execs=$(awk '/stat::number_of_executed_units:/ {print $2}' "$log" | tail -1)
echo "$(date -u +%FT%TZ) $target ${elapsed}s $result execs=${execs:-?}" >> "$build/fuzz-runs.log"
# The committed summary: one row a run. libFuzzer stops at its first finding, so a failed run
# found one (crash, leak, hang or OOM); crashes_fixed is set by hand when the fix lands.
if [ "${FACET_FUZZ_RECORD:-1}" != 0 ]; then
  found=0; [ $rc -eq 0 ] || found=1
  unlogged=0; [ -n "$execs" ] || unlogged=$elapsed
  commit=$(git rev-parse --short HEAD 2>/dev/null || true)
  [ -z "$commit" ] || git diff --quiet HEAD -- . ':!docs/fuzz-runs.csv' 2>/dev/null || commit="$commit+dirty"
  note="$result"
  [ $rc -eq 0 ] || note="$result; input: $(ls -t "$artifacts" 2>/dev/null | head -1 || true)"
  echo "$started,$target,$elapsed,$execs,$unlogged,$found,0,${FACET_FUZZ_KIND:-local},$commit,fuzz.sh,\"$note\"" \
    >> docs/fuzz-runs.csv
fi
if [ $rc -ne 0 ]; then
  echo "fuzz.sh: $target FAILED after ${elapsed}s; inputs left in $artifacts/:" >&2
  ls -t "$artifacts" | head -5 | sed "s|^|  $artifacts/|" >&2
  echo "reproduce: scripts/fuzz.sh $target $artifacts/<file>" >&2
  exit 1
fi
echo "fuzz.sh: $target ran ${elapsed}s, no crash ($(ls "$corpus" | wc -l) corpus inputs)"
