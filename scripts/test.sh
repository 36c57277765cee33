#!/usr/bin/env bash
# The README's test command: set up (deps + Release build, warnings as errors) and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh -DFACET_WERROR=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
