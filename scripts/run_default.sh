#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)" --target seahold
./build/release/bin/seahold run "$@"
