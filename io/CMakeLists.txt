# Project file, meshes, patterns and reports on disk. Depends on modeling/; Qt only for the PDF
# writer (QPdfWriter) and VTK only for .vtp and the offscreen error map.
add_library(sketchfold_io STATIC
  atomic_file.cpp
  project_file_read.cpp
  project_file_write.cpp
  project_json.cpp
  write_mesh.cpp
  write_report.cpp
  write_vtp.cpp
  pattern_sheet.cpp
  write_patterns_svg.cpp
  write_patterns_pdf.cpp
  write_patterns_dxf.cpp
  cutting_drawing.cpp
  write_cutting_tiles.cpp
  errormap_scene.cpp
  render_errormap.cpp
  pattern_painter.cpp
  write_outputs.cpp
  read_mesh_file.cpp
  import_model.cpp
)
target_include_directories(sketchfold_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sketchfold_io PUBLIC sketchfold_modeling nlohmann_json::nlohmann_json PRIVATE ${VTK_LIBRARIES} Qt6::Gui X11::X11)
