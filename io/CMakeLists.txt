# Project file, meshes, patterns and reports on disk: reading and writing files only (what is
# drawn, the PDF sheets and the error map, is app/render/). Depends on modeling/; VTK only for .vtp.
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
  write_patterns_dxf.cpp
  cutting_drawing.cpp
  mesh_file_reader.cpp
  read_obj.cpp
  read_ply.cpp
  read_off.cpp
  read_stl.cpp
  read_mesh_file.cpp
  import_model.cpp
)
target_include_directories(sketchfold_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sketchfold_io PUBLIC sketchfold_modeling nlohmann_json::nlohmann_json PRIVATE ${VTK_LIBRARIES})
