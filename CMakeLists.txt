cmake_minimum_required(VERSION 3.16)
project(FlexNav VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
add_compile_options(-Wall -Wextra)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# core/ must build and test without VTK; the VTK/ParaView half is optional.
option(FLEXNAV_WITH_VTK "Build the VTK module, ParaView plugin and rendering programs" ON)
option(FLEXNAV_BUILD_TESTS "Build the tests" ON)
# The libFuzzer targets (tests/fuzz, clang only): every library they link is instrumented too.
option(FLEXNAV_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang)" OFF)
if (FLEXNAV_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif ()

# ParaView first: its bundled VTK 9.2 is the only VTK FlexNav links (see docs/architecture.md).
if (FLEXNAV_WITH_VTK)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
  # The rendering modules, from ParaView's own VTK (never the system's): this also finds their
  # third-party targets (X11, GLEW, Freetype).
  find_package(VTK REQUIRED PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH COMPONENTS
    ChartsCore CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonTransforms FiltersCore
    FiltersGeneral FiltersSources
    IOGeometry IOImage IOMovie IOOggTheora InteractionStyle RenderingAnnotation RenderingContext2D RenderingContextOpenGL2
    RenderingCore RenderingFreeType RenderingOpenGL2 ViewsContext2D)
endif ()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
# Debian's OpenIGTLink 1.11 ships an old-style config (variables, no imported target): wrapped in one.
find_package(OpenIGTLink REQUIRED NO_MODULE)
find_library(FLEXNAV_OPENIGTLINK_LIBRARY NAMES ${OpenIGTLink_LIBRARIES} HINTS ${OpenIGTLink_LIBRARY_DIRS} REQUIRED)
add_library(FlexNav::OpenIGTLink INTERFACE IMPORTED GLOBAL)
set_target_properties(FlexNav::OpenIGTLink PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${FLEXNAV_OPENIGTLINK_LIBRARY}")

set(FLEXNAV_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(resources/firmware)
add_subdirectory(core)
add_subdirectory(io)
if (FLEXNAV_WITH_VTK)
  add_subdirectory(plugin)
endif ()
add_subdirectory(ui)

if (FLEXNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif ()
