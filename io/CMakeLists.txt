# Project file, meshes, patterns and reports on disk. Depends on modeling/, not on Qt.
add_library(sketchfold_io STATIC
  atomic_file.cpp
  project_file.cpp
  write_mesh.cpp
  write_report.cpp
  write_vtp.cpp
)
target_include_directories(sketchfold_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sketchfold_io PUBLIC sketchfold_modeling nlohmann_json::nlohmann_json PRIVATE ${VTK_LIBRARIES})
