# Measurements too heavy for a Debug build under the sanitizers run here, against an optimized
# (-O2), unsanitized copy of the core built from skin_core's own sources and settings. The
# top-level SKINLAB_SANITIZE adds its flags as directory options; this folder drops them.
foreach(prop COMPILE_OPTIONS LINK_OPTIONS)
  get_directory_property(options ${prop})
  list(FILTER options EXCLUDE REGEX "sanitize")
  set_directory_properties(PROPERTIES ${prop} "${options}")
endforeach()

get_target_property(core_sources skin_core SOURCES)
get_target_property(core_dir skin_core SOURCE_DIR)
set(sources "")
foreach(src ${core_sources})
  if(NOT IS_ABSOLUTE "${src}")
    set(src "${core_dir}/${src}")
  endif()
  list(APPEND sources "${src}")
endforeach()
add_library(skin_core_optimized STATIC ${sources})
target_compile_options(skin_core_optimized PRIVATE -O2 -g0)
foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS LINK_LIBRARIES
             INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS INTERFACE_LINK_LIBRARIES)
  get_target_property(value skin_core ${prop})
  if(value)
    set_target_properties(skin_core_optimized PROPERTIES ${prop} "${value}")
  endif()
endforeach()
# The SIMD kernels as in the core (the source properties there belong to its folder).
set_source_files_properties(${core_dir}/src/core/skinning/fast.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")

add_executable(measure_authored_weights_test authored_weights_test.cpp)
target_link_libraries(measure_authored_weights_test PRIVATE skin_core_optimized GTest::gtest_main)
target_compile_options(measure_authored_weights_test PRIVATE -O2)
target_compile_definitions(measure_authored_weights_test PRIVATE SKINLAB_SHARED_DIR="${SKINLAB_SHARED}")
gtest_discover_tests(measure_authored_weights_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS measure)
