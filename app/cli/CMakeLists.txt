add_executable(sketchfold-cli main.cpp command_support.cpp run_command.cpp flatten_command.cpp headless_display.cpp)
target_link_libraries(sketchfold-cli PRIVATE sketchfold_render)
target_compile_definitions(sketchfold-cli PRIVATE SKETCHFOLD_VERSION="${PROJECT_VERSION}")
