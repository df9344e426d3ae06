add_executable(rbc-bench rbc_bench.cpp coupled_bench.cpp)
target_link_libraries(rbc-bench PRIVATE rbc rbc_warnings benchmark::benchmark)
