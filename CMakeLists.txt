cmake_minimum_required(VERSION 3.25)
# C is required: VTK's config looks for MPI's C bindings (see shared notes on dependencies).
project(sketchfold VERSION 0.1.0 LANGUAGES C CXX)

# Before any find_package: some package configs define BUILD_TESTING=OFF in the cache first.
include(CTest)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build (README: Robustness).
option(SKETCHFOLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SKETCHFOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMesh CONFIG REQUIRED)        # Debian ships no version file: no version here.
find_package(CGAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Ceres REQUIRED)                  # also defines SuiteSparse::CHOLMOD
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets Test)
# List VTK's components: a bare find_package(VTK) asks for its Qt5 module, which must not be linked.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage FiltersCore
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle)
find_package(X11 REQUIRED)                    # the error map checks for a display before VTK does
find_package(PkgConfig REQUIRED)
pkg_check_modules(Clipper REQUIRED IMPORTED_TARGET polyclipping)  # the cutting patterns' allowances

add_subdirectory(modeling)
add_subdirectory(io)
add_subdirectory(app)
vtk_module_autoinit(TARGETS sketchfold_io MODULES ${VTK_LIBRARIES})

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
