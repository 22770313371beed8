# An example d2k plugin, built out of tree against an installed d2k:
#   cmake -S tasks/plugin_example -B build-plugin -DCMAKE_PREFIX_PATH=<d2k prefix>
#   cmake --build build-plugin
#   d2k eval eval.p robot.l --plugin build-plugin/libd2k_example_plugin.so
cmake_minimum_required(VERSION 3.18)
project(d2k_example_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(d2k 0.1 REQUIRED)

# a MODULE library: loaded with dlopen, never linked against
add_library(d2k_example_plugin MODULE plugin.cc)
target_link_libraries(d2k_example_plugin PRIVATE d2k::d2k)
set_target_properties(d2k_example_plugin PROPERTIES PREFIX "lib")
