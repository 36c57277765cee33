#!/usr/bin/env bash
# Installs dependencies and builds Facet (Release) into build/. Usage: scripts/setup.sh [cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
