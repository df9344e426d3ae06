# One program per pipeline stage (docs/design.md), each a thin main over lib/.
set(RBC_STAGES rbc-study rbc-init rbc-simulate rbc-average rbc-fit rbc-plot rbc-validate rbc-report rbc-archive)
foreach(stage ${RBC_STAGES})
  add_executable(${stage} ${stage}.cpp)
  target_link_libraries(${stage} PRIVATE rbc rbc_warnings)
endforeach()
# `make build` builds this one target: one pass over the dependencies instead of one per stage
# (with Makefiles, each --target rechecks the whole library chain).
add_custom_target(stages)
add_dependencies(stages ${RBC_STAGES})
target_link_libraries(rbc-validate PRIVATE rbc_claims)
