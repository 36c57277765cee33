#!/usr/bin/env bash
# Regenerates the reference images of tests/passes/pipelines_test.cpp (tests/data/pipelines/*.png):
# builds test_passes and runs that test case with FACET_UPDATE_REFS=1, so the references come from
# exactly the renders the test compares (one code path). It writes every image, removes the ones
# no pipeline renders any more, and says for each how it differed from the old one. Then look at
# the changed images (tests/data/pipelines/README.md) before committing them.
#
# Usage: scripts/update-pipeline-refs.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
nice cmake --build "$build" --target test_passes -j"${JOBS:-2}"
FACET_UPDATE_REFS=1 "$build/bin/test_passes" \
  -tc="every pipeline renders the default scene*reference image"
echo
echo "Changed references (look at each before committing):"
git status --short -- tests/data/pipelines || true  # (not a git checkout: nothing to list)
