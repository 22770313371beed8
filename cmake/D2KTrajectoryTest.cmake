# d2k_add_trajectory_test: a CTest test that simulates a configuration on a task and checks
# the trajectory against a recorded golden one (`d2k eval TASK CONFIG --compare GOLDEN`). It
# fails, naming the first time and quantity that deviate, when the run strays from the golden
# trajectory by more than the tolerances, or when the design fails in simulation.
#
#   d2k_add_trajectory_test(NAME <test name> TASK <eval.p> CONFIG <robot.l> GOLDEN <golden.csv>
#                           [TOLERANCE_POS <m>] [COMPONENTS <componentDB>])
#
# Relative paths are taken from the calling CMakeLists.txt's folder. TOLERANCE_POS bounds
# tool and target positions (default 0.001 m, `d2k eval --tol-pos`); COMPONENTS replaces the
# bundled catalog. Record a golden file with `d2k eval TASK CONFIG --record golden.csv`.
#
# The d2k command run: D2K_EXECUTABLE when set, else the imported target d2k::command (from
# find_package(d2k)), else the target d2k of the project being built.
include_guard(GLOBAL)

set(D2K_EXECUTABLE "" CACHE FILEPATH
    "d2k command run by d2k_add_trajectory_test (empty: the d2k::command or d2k target)")

function(d2k_add_trajectory_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;TASK;CONFIG;GOLDEN;TOLERANCE_POS;COMPONENTS" "")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "d2k_add_trajectory_test: unexpected arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "d2k_add_trajectory_test: expected a value after ${arg_KEYWORDS_MISSING_VALUES}")
  endif()
  foreach(required NAME TASK CONFIG GOLDEN)
    if(NOT DEFINED arg_${required})
      message(FATAL_ERROR "d2k_add_trajectory_test: expected ${required} <value>")
    endif()
  endforeach()

  if(D2K_EXECUTABLE)
    set(exe "${D2K_EXECUTABLE}")
  elseif(TARGET d2k::command)
    set(exe "$<TARGET_FILE:d2k::command>")
  elseif(TARGET d2k)
    set(exe "$<TARGET_FILE:d2k>")
  else()
    message(FATAL_ERROR "d2k_add_trajectory_test: no d2k command: call find_package(d2k) or set D2K_EXECUTABLE")
  endif()

  foreach(file TASK CONFIG GOLDEN COMPONENTS)
    if(DEFINED arg_${file})
      get_filename_component(arg_${file} "${arg_${file}}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
  endforeach()

  set(command "${exe}" eval "${arg_TASK}" "${arg_CONFIG}" --compare "${arg_GOLDEN}")
  if(DEFINED arg_TOLERANCE_POS)
    if(NOT arg_TOLERANCE_POS MATCHES "^([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?$")
      message(FATAL_ERROR "d2k_add_trajectory_test: expected a non-negative number for TOLERANCE_POS, found ${arg_TOLERANCE_POS}")
    endif()
    list(APPEND command --tol-pos "${arg_TOLERANCE_POS}")
  endif()
  if(DEFINED arg_COMPONENTS)
    list(APPEND command --components "${arg_COMPONENTS}")
  endif()
  add_test(NAME "${arg_NAME}" COMMAND ${command})
  set_tests_properties("${arg_NAME}" PROPERTIES LABELS d2k_trajectory)
endfunction()
