# Tests mirror the library: tests/unit (fast, exact), tests/validation (physics against
# analytic results), tests/pipeline (stages chained on tiny inputs). Labels select them:
#   ctest -L unit | -L validation | -L pipeline
include(GoogleTest)

# One OpenMP thread per test unless a test asks for more: ctest -j runs tests side by side, and
# oversubscribed cores make OpenMP barriers (several per coupled step) crawl.
# ${name}_COST (seconds, optional) lets ctest -j start long tests first on a fresh build;
# ${name}_LIB (optional) links a part of the library instead of all of it.
# ${name}_TIMEOUT (seconds, default 600) ends each of its tests: no test waits without a deadline.
function(rbc_test name label)
  add_executable(${name} ${ARGN})
  set(lib rbc)
  if(DEFINED ${name}_LIB)
    set(lib ${${name}_LIB})
  endif()
  target_link_libraries(${name} PRIVATE ${lib} rbc_warnings GTest::gtest_main)
  set(cost 1)
  if(DEFINED ${name}_COST)
    set(cost ${${name}_COST})
  endif()
  set(timeout 600)
  if(DEFINED ${name}_TIMEOUT)
    set(timeout ${${name}_TIMEOUT})
  endif()
  # A test that GTEST_SKIPs (a tool it needs is not installed) reads as skipped, not passed.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1 COST ${cost}
                       TIMEOUT ${timeout} SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" DISCOVERY_TIMEOUT 60)
endfunction()
set(validation_dense_COST 100)
set(validation_single_cell_COST 30)

rbc_test(unit_lattice unit unit/lattice_test.cpp)
set(unit_fluid_LIB rbc_fluid)  # the single-precision build's test: compiles the fluid only
rbc_test(unit_fluid unit unit/populations_test.cpp)
rbc_test(unit_units unit unit/units_test.cpp unit/scene_test.cpp unit/scene_reference_test.cpp)
target_compile_definitions(unit_units PRIVATE RBC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
rbc_test(unit_analysis unit unit/analysis_test.cpp unit/average_test.cpp unit/average_file_test.cpp unit/replicas_test.cpp)
rbc_test(unit_io unit unit/io_test.cpp)
rbc_test(unit_study unit unit/study_test.cpp unit/top_up_test.cpp unit/cost_test.cpp unit/profiles_test.cpp unit/stability_bound_test.cpp unit/products_test.cpp)
# The shipped studies and profiles (profiles_test.cpp).
target_compile_definitions(unit_study PRIVATE RBC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
rbc_test(unit_membrane unit unit/membrane_test.cpp)
rbc_test(unit_ibm unit unit/ibm_test.cpp)
rbc_test(unit_suspension unit unit/suspension_test.cpp)
rbc_test(unit_contact unit unit/contact_test.cpp)
rbc_test(unit_placement unit unit/placement_test.cpp)
rbc_test(unit_clusters unit unit/clusters_test.cpp)
rbc_test(unit_fit unit unit/fit_test.cpp unit/data_extreme_test.cpp unit/optimum_fit_file_test.cpp unit/tradeoff_test.cpp unit/profile_choice_test.cpp)
set(unit_claims_LIB rbc_claims rbc_fit)
rbc_test(unit_claims unit unit/significance_test.cpp unit/claims_test.cpp)
target_compile_definitions(unit_claims PRIVATE RBC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")  # study/seed/claims.toml
rbc_test(unit_plot unit unit/plot_test.cpp)
# Validation runs in the release build only (minutes of physics; under the sanitizers most of
# an hour), so the sanitizer build does not compile it.
if(NOT RBC_SANITIZE)
  rbc_test(validation_fluid validation
    validation/poiseuille_test.cpp validation/couette_test.cpp validation/shear_wave_test.cpp
    validation/two_viscosity_test.cpp validation/conservation_test.cpp)
  rbc_test(validation_single_cell validation validation/single_cell_test.cpp)
  rbc_test(validation_doublet validation validation/doublet_test.cpp)
  rbc_test(validation_dense validation validation/dense_test.cpp)
endif()

rbc_test(pipeline_stages pipeline pipeline/cell_free_test.cpp pipeline/bad_input_test.cpp
  pipeline/single_cell_test.cpp pipeline/stopping_test.cpp pipeline/fields_test.cpp
  pipeline/restart_test.cpp pipeline/xdmf_test.cpp pipeline/study_expansion_test.cpp pipeline/archive_test.cpp
  pipeline/full_disk_test.cpp pipeline/figures_test.cpp)
target_compile_definitions(pipeline_stages PRIVATE RBC_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                   RBC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                   RBC_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(pipeline_stages rbc-study rbc-init rbc-simulate rbc-average rbc-fit rbc-plot
                 rbc-validate rbc-report rbc-archive)
# `make validate PROFILE=smoke` into a temporary directory (minutes: the release build only).
if(NOT RBC_SANITIZE)
  set(pipeline_make_figures_COST 200)
  set(pipeline_make_figures_TIMEOUT 1800)
  rbc_test(pipeline_make_figures pipeline pipeline/make_figures_test.cpp)
  target_compile_definitions(pipeline_make_figures PRIVATE RBC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                           RBC_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(pipeline_make_figures rbc-study rbc-init rbc-simulate rbc-average rbc-fit
                   rbc-plot rbc-validate rbc-report rbc-archive)
endif()
# The smoke profile through a one-node SLURM cluster started by the test (issue 8): needs root,
# slurm-wlm and munge (.ci/run installs them), else skipped. Minutes: the release build only.
if(NOT RBC_SANITIZE)
  add_test(NAME slurm_smoke_profile
           COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(slurm_smoke_profile PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 COST 300
                       TIMEOUT 1800)
endif()
# Eigen's AVX-512 complex kernels trip GCC 12's (maybe-)uninitialized warnings inside the
# intrinsics headers (seen with -O2 -fsanitize=address).
set_source_files_properties(validation/shear_wave_test.cpp PROPERTIES COMPILE_OPTIONS
                            "-Wno-maybe-uninitialized;-Wno-uninitialized")
# So does libstdc++ 12's std::regex (std::function inside its automaton) under the sanitizers.
set_source_files_properties(pipeline/xdmf_test.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
# The build's layer check refuses a wrong-way include (cmake/check_layer.cmake).
add_test(NAME layering_check COMMAND ${CMAKE_SOURCE_DIR}/tests/layering/check_layer_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layering_check PROPERTIES LABELS unit TIMEOUT 60)
