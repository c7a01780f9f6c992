find_package(benchmark REQUIRED)
add_executable(skinlab_bench skinning_bench.cpp)
target_link_libraries(skinlab_bench PRIVATE skin_core benchmark::benchmark)
