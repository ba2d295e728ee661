#!/usr/bin/env bash
# Configures (Ninja, ccache) and builds sketchfold into build/; binaries land in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
# Two cores: CGAL translation units take up to 1.7 GB each, two at a time fits.
cmake --build build -j 2
