# Qt Test suites, one executable per source file, paths mirroring the code they test.
set(CMAKE_AUTOMOC ON)
set(SKETCHFOLD_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SKETCHFOLD_EXAMPLES ${CMAKE_SOURCE_DIR}/examples)

function(sketchfold_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE sketchfold_render Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SKETCHFOLD_TEST_DATA="${SKETCHFOLD_TEST_DATA}" SKETCHFOLD_EXAMPLES="${SKETCHFOLD_EXAMPLES}"
    SKETCHFOLD_TEST_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}"
    SKETCHFOLD_CLI="$<TARGET_FILE:sketchfold-cli>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

sketchfold_test(test_project_file io/test_project_file.cpp)
sketchfold_test(test_write_patterns io/test_write_patterns.cpp)
target_link_libraries(test_write_patterns PRIVATE Qt6::Gui)
sketchfold_test(test_cutting_outputs io/test_cutting_outputs.cpp)
target_link_libraries(test_cutting_outputs PRIVATE Qt6::Gui)
add_dependencies(test_cutting_outputs sketchfold-cli)
sketchfold_test(test_view_frame modeling/sketch/test_view_frame.cpp)
sketchfold_test(test_stroke_snapping modeling/sketch/test_stroke_snapping.cpp)
sketchfold_test(test_stroke_loops modeling/sketch/test_stroke_loops.cpp)
sketchfold_test(test_conditioning modeling/sketch/test_conditioning.cpp)
sketchfold_test(test_symmetry modeling/sketch/test_symmetry.cpp)
sketchfold_test(test_constraint_figures modeling/silhouette/test_constraint_figures.cpp)
sketchfold_test(test_silhouette_matching modeling/silhouette/test_silhouette_matching.cpp)
sketchfold_test(test_visual_hull modeling/hull/test_visual_hull.cpp)
sketchfold_test(test_border_trim modeling/hull/test_border_trim.cpp)
sketchfold_test(test_curve_reconstruction modeling/tessellate/test_curve_reconstruction.cpp)
sketchfold_test(test_tessellation modeling/tessellate/test_tessellation.cpp)
sketchfold_test(test_crease_seams modeling/tessellate/test_crease_seams.cpp)
sketchfold_test(test_as_2d_as_possible modeling/deform/test_as_2d_as_possible.cpp)
sketchfold_test(test_optimization_loop modeling/optimize/test_optimization_loop.cpp)
sketchfold_test(test_developability_polish modeling/develop/test_developability_polish.cpp)
sketchfold_test(test_pattern_refinement modeling/refine/test_pattern_refinement.cpp)
sketchfold_test(test_unfolding modeling/unfold/test_unfolding.cpp)
sketchfold_test(test_cut_suggestion modeling/suggest/test_cut_suggestion.cpp)
sketchfold_test(test_mesh_repair modeling/import/test_mesh_repair.cpp)
sketchfold_test(test_cutting modeling/cutting/test_cutting.cpp)
sketchfold_test(test_cli app/test_cli.cpp)
add_dependencies(test_cli sketchfold-cli)
sketchfold_test(test_flatten app/test_flatten.cpp)
sketchfold_test(test_headless_display app/test_headless_display.cpp ${CMAKE_SOURCE_DIR}/app/cli/headless_display.cpp)
add_dependencies(test_flatten sketchfold-cli)
target_link_libraries(test_cli PRIVATE Qt6::Gui)

# Benchmarks print their figures (build/bin/bench_*). ctest runs the quick one so it keeps working;
# bench_optimization's 32k case takes minutes and is run by hand.
function(sketchfold_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sketchfold_render Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SKETCHFOLD_TEST_DATA="${SKETCHFOLD_TEST_DATA}" SKETCHFOLD_EXAMPLES="${SKETCHFOLD_EXAMPLES}")
endfunction()
sketchfold_benchmark(bench_initialization benchmarks/bench_initialization.cpp)
add_test(NAME bench_initialization COMMAND bench_initialization)
sketchfold_benchmark(bench_optimization benchmarks/bench_optimization.cpp)
sketchfold_benchmark(bench_unfolding benchmarks/bench_unfolding.cpp)
add_test(NAME bench_unfolding COMMAND bench_unfolding)
sketchfold_benchmark(bench_pipeline benchmarks/bench_pipeline.cpp)
target_compile_definitions(bench_pipeline PRIVATE SKETCHFOLD_CLI="$<TARGET_FILE:sketchfold-cli>")
add_dependencies(bench_pipeline sketchfold-cli)
add_test(NAME bench_pipeline COMMAND bench_pipeline --quick)
sketchfold_benchmark(bench_flatten benchmarks/bench_flatten.cpp)
add_test(NAME bench_flatten COMMAND bench_flatten)

# The generated corpus (tests/corpus): 20 designs drawn by a fixed seed, none may crash, hang
# or name a stroke it does not have (bench_corpus.py runs the whole corpus by hand).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME corpus_subset COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/bench_corpus.py
         $<TARGET_FILE:sketchfold-cli> --subset 20 --check)

# GUI tests: the application driven through Qt input events (under xvfb-run, see .ci/run).
sketchfold_test(test_replay gui/test_replay.cpp gui/replay_player.cpp)
target_link_libraries(test_replay PRIVATE sketchfold_gui)
add_dependencies(test_replay sketchfold-cli)

# The sanitizer build (SKETCHFOLD_SANITIZE) runs several times slower: child processes and Qt
# Test functions get longer to finish, and UBSan reads its suppressions (CGAL's own casts).
if(SKETCHFOLD_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT
    "SKETCHFOLD_TEST_TIME_SCALE=10;QTEST_FUNCTION_TIMEOUT=3000000;ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/ubsan.supp")
endif()
