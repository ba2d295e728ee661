#!/usr/bin/env bash
# Install what is needed, build, and run every test suite through ctest (GUI suites under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/build.sh
cd build
xvfb-run -a ctest --output-on-failure --no-tests=error --timeout 600 -j 2
