# The sketching application. Everything but main.cpp is a library, for the GUI tests.
set(CMAKE_AUTOMOC ON)
add_library(sketchfold_gui STATIC
  document.cpp
  sketch_commands.cpp
  sketch_canvas.cpp
  outline_seam_drawing.cpp
  model_view.cpp
  pattern_view.cpp
  pipeline_runner.cpp
  live_preview.cpp
  seam_proposals.cpp
  model_importer.cpp
  main_window.cpp
  main_window_files.cpp
  fidelity_summary.cpp
)
target_include_directories(sketchfold_gui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sketchfold_gui PUBLIC sketchfold_render Qt6::Widgets Qt6::OpenGLWidgets ${VTK_LIBRARIES})
add_executable(sketchfold main.cpp)
target_link_libraries(sketchfold PRIVATE sketchfold_gui)
vtk_module_autoinit(TARGETS sketchfold_gui MODULES ${VTK_LIBRARIES})
