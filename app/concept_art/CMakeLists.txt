add_executable(sketchfold-concept-art main.cpp)
target_link_libraries(sketchfold-concept-art PRIVATE sketchfold_io Qt6::Gui)
