# The rbc2d library: one target per layer, each linking only the layers it uses; a file that
# includes a header of a layer its target does not link fails the build (cmake/check_layer.cmake).
# The graph, lowest first (docs/design.md draws it):
#
#   lattice  parallel  units  membrane  analysis
#   fluid      -> lattice, parallel
#   contact    -> membrane               ibm -> membrane
#   suspension -> contact, fluid, ibm, membrane, parallel, units
#   observe    -> contact, fluid, ibm, membrane, suspension
#   io         -> membrane, observe, suspension, units
#   results    -> analysis, io           (avg.json as types: the one place its keys are named)
#   run        -> analysis, fluid, io, observe, results, suspension, units
#   study      -> analysis, results, units
#   fit        -> analysis, results      claims -> analysis, results
#   plot       -> analysis, io, membrane, observe, results, run
#
# The fluid layer is compiled alone by the single-precision build (make test-float).

# What every layer may use from outside the project.
add_library(rbc_external INTERFACE)
target_include_directories(rbc_external INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_include_directories(rbc_external SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS} ${GSL_INCLUDE_DIRS})
target_link_libraries(rbc_external INTERFACE OpenMP::OpenMP_CXX rbc_options ${HDF5_LIBRARIES} Eigen3::Eigen GSL::gsl
                      fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus CLI11::CLI11)
target_compile_definitions(rbc_external INTERFACE ${HDF5_DEFINITIONS})

# rbc_layer(NAME DEPS <layers> [HEADERS_ONLY]): target rbc_NAME of lib/NAME/*.cpp.
function(rbc_layer name)
  cmake_parse_arguments(L "HEADERS_ONLY" "" "DEPS" ${ARGN})
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layer_${name}.ok)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.hpp)
  list(JOIN L_DEPS "," allowed)
  add_custom_command(OUTPUT ${stamp}
                     COMMAND ${CMAKE_COMMAND} -DLIB=${CMAKE_CURRENT_SOURCE_DIR} -DLAYER=${name} "-DALLOWED=${allowed}"
                             -DSTAMP=${stamp} -P ${PROJECT_SOURCE_DIR}/cmake/check_layer.cmake
                     DEPENDS ${sources} ${PROJECT_SOURCE_DIR}/cmake/check_layer.cmake
                     COMMENT "Checking the includes of layer ${name}")
  add_custom_target(rbc_${name}_layering DEPENDS ${stamp})
  if(L_HEADERS_ONLY)
    add_library(rbc_${name} INTERFACE)
    target_link_libraries(rbc_${name} INTERFACE rbc_external)
    foreach(d ${L_DEPS})
      target_link_libraries(rbc_${name} INTERFACE rbc_${d})
    endforeach()
  else()
    file(GLOB cpp CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
    add_library(rbc_${name} ${cpp})
    target_link_libraries(rbc_${name} PUBLIC rbc_external PRIVATE rbc_warnings)
    foreach(d ${L_DEPS})
      target_link_libraries(rbc_${name} PUBLIC rbc_${d})
    endforeach()
    add_dependencies(rbc_${name} rbc_version)
  endif()
  add_dependencies(rbc_${name} rbc_${name}_layering)
endfunction()

rbc_layer(lattice HEADERS_ONLY)
rbc_layer(parallel HEADERS_ONLY)
rbc_layer(units)
rbc_layer(membrane)
rbc_layer(analysis)
rbc_layer(fluid DEPS lattice parallel)
rbc_layer(contact DEPS membrane)
rbc_layer(ibm DEPS membrane)
rbc_layer(suspension DEPS contact fluid ibm membrane parallel units)
rbc_layer(observe DEPS contact fluid ibm membrane suspension)
rbc_layer(io DEPS membrane observe suspension units)
rbc_layer(results DEPS analysis io)
rbc_layer(run DEPS analysis fluid io observe results suspension units)
rbc_layer(study DEPS analysis results units)
rbc_layer(fit DEPS analysis results)
rbc_layer(claims DEPS analysis results)
rbc_layer(plot DEPS analysis io membrane observe results run)

# Every layer together, for the stages and tests that use most of them.
add_library(rbc INTERFACE)
target_link_libraries(rbc INTERFACE rbc_plot rbc_claims rbc_fit rbc_study rbc_run)
