#!/usr/bin/env bash
# The README's test command (and CI's): set up (deps + Release build, warnings as errors), run
# every test through ctest, then the windowed smoke test (`facet view` under Xvfb must give the
# same picture as the headless `facet render` of the same view), then the hardening half
# (scripts/test-hardening.sh): the whole suite again under ASan + UBSan + LSan, and each fuzzer
# for 60 s. Any failure or sanitizer report fails the run.
#
# FACET_TEST_HARDENING=0 skips the hardening half (about 15 of the ~25 minutes on 2 cores) for a
# quick local check; CI never sets it.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
# FACET_UNITY (CMakeLists.txt): the libraries compile in batches, which a from-scratch build (CI)
# gains most from; FACET_UNITY=OFF keeps one translation unit per file.
unity=-DFACET_UNITY=${FACET_UNITY:-ON}
export FACET_UNITY_FLAG=$unity
bash scripts/setup.sh -DFACET_WERROR=ON "$unity"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
bash scripts/smoke-window.sh
release_done=$(date +%s)
if [ "${FACET_TEST_HARDENING:-1}" != 0 ]; then
  bash scripts/test-hardening.sh
fi
echo "test.sh: Release build + suite + window smoke $((release_done - start))s, all $(( $(date +%s) - start ))s"
