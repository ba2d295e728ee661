# What is drawn, shared by the application and the CLI: the pattern sheet painted with QPainter
# (the views, the PDF sheets and their tiles), the error-map scene in VTK (the 3D view, the
# offscreen errormap.png), and the run's output files, drawn ones included.
add_library(sketchfold_render STATIC
  pattern_painter.cpp
  pdf_file.cpp
  write_pdf.cpp
  write_tiled_pdf.cpp
  errormap_scene.cpp
  render_errormap.cpp
  write_outputs.cpp
)
target_include_directories(sketchfold_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sketchfold_render PUBLIC sketchfold_io Qt6::Gui ${VTK_LIBRARIES} PRIVATE X11::X11)
vtk_module_autoinit(TARGETS sketchfold_render MODULES ${VTK_LIBRARIES})
