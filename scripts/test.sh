#!/usr/bin/env bash
# The README's test command: set up (deps + Release build, warnings as errors), run every test
# through ctest, then the windowed smoke test: `facet view` under Xvfb must give the same picture
# as the headless `facet render` of the same view.
# FACET_TEST_HARDENING=1 adds the hardening half (scripts/test-hardening.sh): the whole suite
# under ASan + UBSan, then each fuzzer for 60 s; any report fails the run. Off by default until
# a full sanitizer run of the suite has been seen green on the CI machine (README, Hardening).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh -DFACET_WERROR=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
bash scripts/smoke-window.sh
if [ "${FACET_TEST_HARDENING:-0}" = 1 ]; then
  bash scripts/test-hardening.sh
fi
