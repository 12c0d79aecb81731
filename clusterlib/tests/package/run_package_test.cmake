# Installs the built library into a scratch prefix, then configures, builds and
# runs two consumers: one through find_package(clusterlib CONFIG), one through
# add_subdirectory of the source tree.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Unspecified)
foreach(kind find_package add_subdirectory)
  set(build ${WORK_DIR}/${kind})
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/clusterlib/tests/package/${kind} -B ${build} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCLUSTERLAB_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
  run(${CMAKE_COMMAND} --build ${build})
  run(${build}/consumer)
endforeach()
run(${WORK_DIR}/find_package/consumer_drop_in)
message(STATUS "package consumers built and ran")
