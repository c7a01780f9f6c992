find_package(GTest REQUIRED)

# Real models and the validator corpus live beside the checkout (../shared), never copied in.
get_filename_component(SKINLAB_SHARED "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# Each tests/core/*_test.cpp is its own executable, registered test by test with ctest.
file(GLOB CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
include(GoogleTest)
foreach(src ${CORE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE skin_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKINLAB_SHARED_DIR="${SKINLAB_SHARED}"
    SKINLAB_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
    SKINLAB_BINARY="$<TARGET_FILE:skinlab>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # A hang is a failure: no test of the core needs more than a few seconds.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endforeach()

# Render tests: a headless OSMesa context, as CI has.
file(GLOB RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
foreach(src ${RENDER_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE skin_render GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKINLAB_SHARED_DIR="${SKINLAB_SHARED}"
    SKINLAB_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
    SKINLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/golden"
    SKINLAB_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-output")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

# The command line as a user runs it.
add_test(NAME cli_bake_every_shared_model
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_all.sh $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/assets)
set_tests_properties(cli_bake_every_shared_model PROPERTIES TIMEOUT 300)
add_test(NAME cli_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.sh $<TARGET_FILE:skinlab>)
