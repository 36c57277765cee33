#!/usr/bin/env bash
# The hardening half of CI (scripts/test.sh runs it after the Release suite):
#   1. the whole test suite under ASan + UBSan + LSan (scripts/test-sanitize.sh, build-asan):
#      any report aborts its test, so one report fails this script;
#   2. each libFuzzer target for FACET_CI_FUZZ_SECONDS (default 60) from its seed corpus
#      (scripts/fuzz.sh, build-fuzz): a crash, leak, hang or OOM fails this script.
# Prints how long each step took. Needs what scripts/install-deps.sh installs (clang,
# libclang-rt-14-dev for libFuzzer).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FACET_CI_FUZZ_SECONDS:-60}
# Per-input limit: a real hang never finishes; 30 s keeps a busy machine from faking one.
export FACET_FUZZ_TIMEOUT=${FACET_FUZZ_TIMEOUT:-30}
# These 60 s runs write no row to docs/fuzz-runs.csv by default: the test command must leave the
# tree as it found it (CI's clone is thrown away anyway). FACET_FUZZ_RECORD=1 records them, as
# kind "ci": the fuzz tables do not count such runs in the seconds (a crash one finds is counted).
export FACET_FUZZ_RECORD=${FACET_FUZZ_RECORD:-0}
export FACET_FUZZ_KIND=${FACET_FUZZ_KIND:-ci}
t0=$(date +%s)
bash scripts/test-sanitize.sh
t1=$(date +%s)
# Built together first so that the 60 s of each run are spent fuzzing, not compiling.
command -v clang++ >/dev/null || { echo "test-hardening: clang++ missing (scripts/install-deps.sh)" >&2; exit 2; }
for target in fuzz_pipeline fuzz_scene fuzz_image; do
  bash scripts/fuzz.sh "$target" "$seconds"
done
t2=$(date +%s)
echo "test-hardening: sanitizer suite $((t1 - t0))s, fuzzers (build + 3 x ${seconds}s) $((t2 - t1))s"
