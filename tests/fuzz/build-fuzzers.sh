#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) into build-fuzz/; see README.md here.
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p build-fuzz
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I . -I modeling -I /usr/include/eigen3 \
  tests/fuzz/fuzz_project_reader.cpp io/project_file.cpp io/atomic_file.cpp \
  modeling/diagnostics/diagnostic.cpp modeling/sketch/sketch.cpp modeling/sketch/view_frame.cpp \
  modeling/sketch/outline.cpp modeling/sketch/validate_sketch.cpp \
  -lgmp -lmpfr -o build-fuzz/fuzz_project_reader
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I . -I modeling -I /usr/include/eigen3 \
  tests/fuzz/fuzz_model_reader.cpp io/read_mesh_file.cpp modeling/import/mesh_repair.cpp modeling/mesh/model_mesh.cpp \
  modeling/diagnostics/diagnostic.cpp modeling/sketch/sketch.cpp \
  -lOpenMeshCore -o build-fuzz/fuzz_model_reader
echo "built build-fuzz/fuzz_project_reader and build-fuzz/fuzz_model_reader"
