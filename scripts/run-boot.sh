#!/usr/bin/env bash
# The main job: install what is needed, build, and model the ankle boot example into out/boot/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/build.sh
./build/bin/sketchfold-cli run examples/boot/boot.sfold -o out/boot
echo "outputs in $(pwd)/out/boot:"
ls out/boot
