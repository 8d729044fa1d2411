#!/usr/bin/env bash
# Installs the dependencies, fetches the real test sequences, builds the release preset and runs
# the whole test suite with CTest (2 jobs). Exit status: CTest's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/fetch_test_data.sh build/testdata
cmake --preset release
cmake --build --preset release -j "$(nproc)"
ctest --preset release
