find_package(benchmark REQUIRED)
add_executable(skinlab_bench skinning_bench.cpp)
target_link_libraries(skinlab_bench PRIVATE skin_core benchmark::benchmark)

get_filename_component(SKINLAB_SHARED "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
add_executable(skinlab_render_bench render_bench.cpp)
target_link_libraries(skinlab_render_bench PRIVATE skin_render benchmark::benchmark)
target_compile_definitions(skinlab_render_bench PRIVATE SKINLAB_SHARED_DIR="${SKINLAB_SHARED}"
                                                        SKINLAB_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")

add_executable(skinlab_viewer_bench viewer_bench.cpp)
target_link_libraries(skinlab_viewer_bench PRIVATE skin_core benchmark::benchmark)
target_compile_definitions(skinlab_viewer_bench PRIVATE SKINLAB_SHARED_DIR="${SKINLAB_SHARED}")

add_executable(skinlab_paint_bench paint_bench.cpp)
target_link_libraries(skinlab_paint_bench PRIVATE skin_app benchmark::benchmark)
target_compile_definitions(skinlab_paint_bench PRIVATE SKINLAB_SHARED_DIR="${SKINLAB_SHARED}")

add_executable(skinlab_autoweights_bench autoweights_bench.cpp)
target_link_libraries(skinlab_autoweights_bench PRIVATE skin_core benchmark::benchmark)
