# The rbc2d library: one concept per folder (DESIGN.md sec. 4), one target.
add_library(rbc
  fluid/boundaries.cpp
  fluid/collide_stream.cpp
  fluid/fluid.cpp
  fluid/poiseuille.cpp
  fluid/populations.cpp
)
target_include_directories(rbc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rbc PUBLIC OpenMP::OpenMP_CXX rbc_options PRIVATE rbc_warnings)
