add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(concept_art)
add_subdirectory(gui)
