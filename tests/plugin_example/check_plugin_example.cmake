# cmake -DD2K_BUILD_DIR=... -DD2K_SOURCE_DIR=... -DSCRATCH=... -P check_plugin_example.cmake
# Installs the built d2k into SCRATCH/prefix, builds tasks/plugin_example out of tree against it
# (find_package(d2k), d2k::d2k), then runs the installed d2k with the plugin: `d2k eval` of the
# example robot on the plugin's circleEvaluator, and a small `d2k synth` on two threads.
foreach(v D2K_BUILD_DIR D2K_SOURCE_DIR SCRATCH)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "expected -D${v}=...")
  endif()
endforeach()
set(prefix ${SCRATCH}/prefix)
file(REMOVE_RECURSE ${SCRATCH})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${D2K_BUILD_DIR} --prefix ${prefix})
foreach(f bin/d2k lib/libd2k.so include/d2k/plugin.h include/d2k/version.h lib/cmake/d2k/d2kTargets.cmake
        share/d2k/tasks/plugin_example/CMakeLists.txt)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()

# the example, from the installed copy, built out of tree
set(example ${prefix}/share/d2k/tasks/plugin_example)
# with d2k's own compiler: a plugin stamps its C++ ABI, which differs between g++ and clang++
# (the sanitizer build is clang's)
run(${CMAKE_COMMAND} -S ${example} -B ${SCRATCH}/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX})
run(${CMAKE_COMMAND} --build ${SCRATCH}/build)
set(plugin ${SCRATCH}/build/libd2k_example_plugin.so)
set(d2k ${CMAKE_COMMAND} -E env --unset=D2K_DATA_DIR ${prefix}/bin/d2k)

# its types are listed as the plugin's
run(${d2k} types --plugin ${plugin} --json)
foreach(type solidBar linkCountMetric circleEvaluator)
  if(NOT out MATCHES "\"name\": \"${type}\"")
    message(FATAL_ERROR "d2k types does not list ${type}:\n${out}")
  endif()
endforeach()

# the robot (one solidBar and one hollowTube: two links) completes the plugin's circle
run(${d2k} eval ${example}/eval.p ${example}/robot.l --plugin ${plugin} --json)
string(JSON status GET "${out}" status)
string(JSON completed GET "${out}" completed)
string(JSON links GET "${out}" metrics linkCountMetric value)
if(NOT status STREQUAL "ok" OR NOT completed STREQUAL "ON" OR NOT links EQUAL 2)
  message(FATAL_ERROR "d2k eval with the plugin: status ${status}, completed ${completed}, links ${links}\n${out}")
endif()

# the conformance test over every registered type, the plugin's included, with its task
if(DEFINED CONFORMANCE)
  run(${CMAKE_COMMAND} -E env D2K_CONFORMANCE_PLUGINS=${plugin}
      D2K_CONFORMANCE_SAMPLES=${example}/eval.p=${example}/robot.l ${CONFORMANCE})
endif()

# a small synthesis on two threads with the plugin's module type, metric and evaluator
run(${d2k} synth ${example}/pm.p --plugin ${plugin} --threads 2 --budget 40 --quiet --out ${SCRATCH}/run)
if(NOT EXISTS ${SCRATCH}/run/summary.json OR NOT out MATCHES "linkCountMetric")
  message(FATAL_ERROR "d2k synth with the plugin:\n${out}")
endif()
file(REMOVE_RECURSE ${SCRATCH})
