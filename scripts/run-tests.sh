#!/usr/bin/env bash
# Install what is needed, build, and run every test suite through ctest (GUI suites under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/build.sh
cd build
# A 24-bit screen large enough for the application window (VTK needs true colour).
xvfb-run -a -s "-screen 0 1920x1200x24" ctest --output-on-failure --no-tests=error --timeout 600 -j 2
