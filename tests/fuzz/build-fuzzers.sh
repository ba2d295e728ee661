#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) into build-fuzz/; see README.md here.
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p build-fuzz
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I . -I modeling -I /usr/include/eigen3 \
  tests/fuzz/fuzz_model_reader.cpp io/read_mesh_file.cpp io/mesh_file_reader.cpp io/read_obj.cpp io/read_ply.cpp \
  io/read_off.cpp io/read_stl.cpp modeling/import/mesh_repair.cpp modeling/mesh/model_mesh.cpp \
  modeling/diagnostics/diagnostic.cpp modeling/sketch/sketch.cpp \
  -lOpenMeshCore -o build-fuzz/fuzz_model_reader
# The project-reader and pipeline targets link the release build's modeling library
# (scripts/build.sh first): only the harness and the reader are instrumented, so libFuzzer
# mutates without the library's coverage, and the library runs without ASan (a clang ASan build
# of the CGAL code takes longer than this allows).
[ -f build/modeling/libsketchfold_modeling.a ] || { echo "run scripts/build.sh first" >&2; exit 1; }
PROJECT_IO="io/project_file_read.cpp io/project_file_write.cpp io/project_json.cpp io/atomic_file.cpp"
MODELING_LIBS="-lOpenMeshCore -lpolyclipping -lgmpxx -lmpfr -lgmp /usr/lib/x86_64-linux-gnu/libceres.a -lglog -lgflags -lspqr
  -lcholmod -lamd -lcamd -lccolamd -lcolamd -lsuitesparseconfig -lcxsparse -llapack -lblas -lpthread"
# The project reader conditions what it reads (asModelled), so it links the modeling library too.
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -D_USE_MATH_DEFINES -I . -I modeling -isystem /usr/include/eigen3 \
  tests/fuzz/fuzz_project_reader.cpp $PROJECT_IO build/modeling/libsketchfold_modeling.a $MODELING_LIBS \
  -o build-fuzz/fuzz_project_reader
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer -D_USE_MATH_DEFINES -I . -I modeling -isystem /usr/include/eigen3 \
  tests/fuzz/fuzz_pipeline.cpp $PROJECT_IO build/modeling/libsketchfold_modeling.a $MODELING_LIBS -o build-fuzz/fuzz_pipeline
echo "built build-fuzz/fuzz_project_reader, build-fuzz/fuzz_model_reader and build-fuzz/fuzz_pipeline"
