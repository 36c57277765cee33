#!/usr/bin/env bash
# The README's test command: set up (deps + Release build, warnings as errors), run every test
# through ctest, then the windowed smoke test: `facet view` under Xvfb must give the same picture
# as the headless `facet render` of the same view.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh -DFACET_WERROR=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
bash scripts/smoke-window.sh
