cmake_minimum_required(VERSION 3.18)
project(d2k VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(D2K_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(D2K_BUILD_TESTS "Build the test suite" ON)
option(D2K_BUILD_BENCHMARKS "Build the benchmarks in tools/" ON)

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)  # headless rendering (libegl-dev)
find_package(PNG REQUIRED)                    # render output (libpng-dev)

add_compile_options(-Wall -Wextra)
if(D2K_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# where the bundled data lives, so that `d2k` finds its catalog and tasks from any directory:
# an installed d2k takes it from D2K_INSTALL_DATA_DIR beside its bin folder, a build tree
# from the source tree (src/io/data_dir.cc)
set(D2K_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(D2K_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/d2k")
file(RELATIVE_PATH D2K_INSTALLED_DATA_DIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/d2k")

file(GLOB_RECURSE D2K_LIB_SOURCES CONFIGURE_DEPENDS src/*.cc)
list(FILTER D2K_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(d2k_lib STATIC ${D2K_LIB_SOURCES})
target_include_directories(d2k_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(d2k_lib PUBLIC mujoco::mujoco Eigen3::Eigen tinyxml2::tinyxml2 OpenMP::OpenMP_CXX
  OpenGL::EGL PNG::PNG nlohmann_json::nlohmann_json)
target_compile_definitions(d2k_lib PUBLIC
  D2K_VERSION="${PROJECT_VERSION}"
  D2K_DATA_DIR="${D2K_DATA_DIR}")
target_compile_definitions(d2k_lib PRIVATE D2K_INSTALLED_DATA_DIR="${D2K_INSTALLED_DATA_DIR}")
# nothing reads errno after a math function: without it sqrt is one instruction, not a test
# and a branch to the library (the same results, bit for bit)
target_compile_options(d2k_lib PRIVATE -fno-math-errno)

file(GLOB_RECURSE D2K_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cc)
add_executable(d2k ${D2K_CLI_SOURCES})
target_link_libraries(d2k PRIVATE d2k_lib)

# `cmake --install`: the command, its data, and a CMake package for projects that run d2k in
# their tests (find_package(d2k), then d2k_add_trajectory_test from cmake/D2KTrajectoryTest.cmake)
set(D2K_INSTALL_CMAKE_DIR lib/cmake/d2k)
install(TARGETS d2k EXPORT d2kTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY components mjcf_templates tasks DESTINATION ${D2K_INSTALL_DATA_DIR})
# d2k view's page and the npm files it copies (src/report/viewer_folder.cc), in the layout of
# the source tree; the npm ones only when tools/js/node_modules is there (npm ci)
install(FILES tools/js/viewer/index.html tools/js/viewer/viewer.mjs tools/js/viewer/strip.mjs DESTINATION ${D2K_INSTALL_DATA_DIR}/tools/js/viewer)
foreach(npm_file mujoco-js/dist/mujoco_wasm.js three/build/three.module.js three/build/three.core.js
        three/examples/jsm/controls/OrbitControls.js)
  get_filename_component(npm_dir ${npm_file} DIRECTORY)
  install(FILES tools/js/node_modules/${npm_file} DESTINATION ${D2K_INSTALL_DATA_DIR}/tools/js/node_modules/${npm_dir} OPTIONAL)
endforeach()
install(EXPORT d2kTargets NAMESPACE d2k:: DESTINATION ${D2K_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/d2kConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/d2kConfig.cmake
  INSTALL_DESTINATION ${D2K_INSTALL_CMAKE_DIR} PATH_VARS D2K_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/d2kConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES cmake/D2KTrajectoryTest.cmake ${CMAKE_CURRENT_BINARY_DIR}/d2kConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/d2kConfigVersion.cmake DESTINATION ${D2K_INSTALL_CMAKE_DIR})

if(D2K_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(D2K_BUILD_BENCHMARKS)
  add_subdirectory(tools)
endif()
