find_package(GTest REQUIRED)

# Real models and the validator corpus live beside the checkout (../shared), never copied in.
get_filename_component(SKINLAB_SHARED "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# Each tests/<dir>/*_test.cpp is its own executable, registered test by test with ctest.
# Core tests link the core alone; render tests get a headless OSMesa context, as CI has.
include(GoogleTest)
function(skinlab_add_tests dir library timeout)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      SKINLAB_SHARED_DIR="${SKINLAB_SHARED}"
      SKINLAB_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
      SKINLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/render/golden"
      SKINLAB_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-output"
      SKINLAB_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
      SKINLAB_SOURCE_TESTS="${CMAKE_CURRENT_SOURCE_DIR}")
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # A hang is a failure: the timeout is ample for the slowest case under the sanitizers.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
  endforeach()
endfunction()
skinlab_add_tests(core skin_core 120)
# ddm_test runs a dense transcription of libigl's DDM (Eigen's SparseLU over 200 columns, p = 20):
# unoptimised Eigen would take minutes under the sanitizers.
set_source_files_properties(core/ddm_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")
# The fuzzers' findings (fuzz/): the GL-free script and settings parsers too, and the fuzz input format.
target_link_libraries(fuzz_regressions_test PRIVATE skin_app_formats)
target_include_directories(fuzz_regressions_test PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
skinlab_add_tests(render skin_render 300)
skinlab_add_tests(app skin_app 120)
# Tests that extend skinlab from outside (a skinning method registered in the test binary).
skinlab_add_tests(extension skin_cli 120)
# Measurements over every shared model, built optimized and unsanitized (tests/measure).
add_subdirectory(measure)

# The command line as a user runs it: every shared model baked at rest and through each
# animation, one test per model and method so that each stays short under the sanitizers (the
# whole sweep took a minute). The folder must hold its 10 model files (MANIFEST.md: 8 folders,
# CesiumMan and SimpleSkin also as separate-file glTF): a missing or emptied folder fails
# cli_bake_shared_assets_present even though it registers no per-model test.
set(bake_all ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_all.sh)
add_test(NAME cli_bake_shared_assets_present
  COMMAND ${bake_all} $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/assets --least 10 --count-only)
# The real-world files from today's exporters (MANIFEST.md there: 4 folders) get the same.
add_test(NAME cli_bake_real_world_present
  COMMAND ${bake_all} $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/real-world --least 4 --count-only)
foreach(folder assets real-world)
  file(GLOB shared_models CONFIGURE_DEPENDS RELATIVE ${SKINLAB_SHARED}/${folder}
       ${SKINLAB_SHARED}/${folder}/*/*.glb ${SKINLAB_SHARED}/${folder}/*/*.gltf ${SKINLAB_SHARED}/${folder}/*/*.vrm
       ${SKINLAB_SHARED}/${folder}/*/glTF/*.gltf)
  foreach(model ${shared_models})
    string(MAKE_C_IDENTIFIER "${model}" id)
    foreach(method lbs dqs)
      add_test(NAME cli_bake_${id}_${method}
        COMMAND ${bake_all} $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/${folder} --only ${model} --method ${method})
      set_tests_properties(cli_bake_${id}_${method} PROPERTIES TIMEOUT 300)
    endforeach()
  endforeach()
endforeach()
# ...and the script itself fails where there is nothing to bake.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli/empty-assets)
add_test(NAME cli_bake_all_fails_on_an_empty_folder
  COMMAND ${bake_all} $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_BINARY_DIR}/cli/empty-assets)
add_test(NAME cli_bake_all_fails_on_a_missing_folder
  COMMAND ${bake_all} $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_BINARY_DIR}/cli/no-such-folder)
set_tests_properties(cli_bake_all_fails_on_an_empty_folder PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL: 0 models in .*, expected at least 1")
set_tests_properties(cli_bake_all_fails_on_a_missing_folder PROPERTIES PASS_REGULAR_EXPRESSION "FAIL: no assets folder at ")
add_test(NAME cli_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.sh $<TARGET_FILE:skinlab>)
set_tests_properties(cli_errors PROPERTIES TIMEOUT 120)

# The real window under Xvfb, driven by scripts of input events (tests/ui).
foreach(ui candy_wrapper shared_model ik_and_files paint autoweights grid_views bind methods sweep keyframes
        gizmo_translate gizmo_axis gizmo_views select seam camera save_continue)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/${ui})
  file(MAKE_DIRECTORY ${dir})
  set(model "")
  if(ui STREQUAL "shared_model" OR ui STREQUAL "paint" OR ui STREQUAL "autoweights")
    set(model ${SKINLAB_SHARED}/assets/CesiumMan/CesiumMan.glb)
  endif()
  if(ui STREQUAL "seam")
    set(model ${CMAKE_SOURCE_DIR}/assets/gloved_arm.glb)
  endif()
  if(ui STREQUAL "bind")
    set(model ${CMAKE_CURRENT_SOURCE_DIR}/data/unbound_candy_wrapper.glb)
  endif()
  add_test(NAME ui_${ui}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/${ui}.txt ${model}
    WORKING_DIRECTORY ${dir})
  set_tests_properties(ui_${ui} PROPERTIES TIMEOUT 300)
endforeach()
# The gizmos' pictures again at UI scale 2 (HiDPI): handles, highlights and readout scale with it.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/gizmo_views_scale2)
file(MAKE_DIRECTORY ${dir})
add_test(NAME ui_gizmo_views_scale2
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/gizmo_views.txt
          --ui-scale 2
  WORKING_DIRECTORY ${dir})
set_tests_properties(ui_gizmo_views_scale2 PROPERTIES TIMEOUT 300)
# IK on a VRM avatar (real-world file): a pole target and the inferred elbow hinge.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/ik_pole_limit)
file(MAKE_DIRECTORY ${dir})
add_test(NAME ui_ik_pole_limit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/ik_pole_limit.txt
          ${SKINLAB_SHARED}/real-world/Godette/Godette_vrm_v4.vrm
  WORKING_DIRECTORY ${dir})
set_tests_properties(ui_ik_pole_limit PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
# A VRM avatar (real-world file): opened from its front, humanoid bones in the joint tree.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/vrm)
file(MAKE_DIRECTORY ${dir})
add_test(NAME ui_vrm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/vrm.txt
          ${SKINLAB_SHARED}/real-world/Godette/Godette_vrm_v4.vrm
  WORKING_DIRECTORY ${dir})
set_tests_properties(ui_vrm PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
# The joint tree on a 68-joint avatar: expand and collapse all, elided names, eye and padlock.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/joint_tree)
file(MAKE_DIRECTORY ${dir})
add_test(NAME ui_joint_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/joint_tree.txt
          ${SKINLAB_SHARED}/real-world/Godette/Godette_vrm_v4.vrm
  WORKING_DIRECTORY ${dir})
set_tests_properties(ui_joint_tree PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ui/ik_and_files/bad.gltf "{ this is not json")
# Painting on the generated 100k-vertex rig: the triangle tree and the per-dab re-skinning give
# exactly the weights of the brute-force reference paths.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/ui/paint_large)
file(MAKE_DIRECTORY ${dir})
add_test(NAME ui_paint_large
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/paint_large.sh $<TARGET_FILE:skinlab> ${CMAKE_CURRENT_SOURCE_DIR}/ui/paint_large.txt
  WORKING_DIRECTORY ${dir})
set_tests_properties(ui_paint_large PROPERTIES TIMEOUT 300)
# File > Open and Save Pose through the ImGui file browser (the script needs absolute paths).
set(UI_DIR ${CMAKE_CURRENT_BINARY_DIR}/ui/file_browser)
file(MAKE_DIRECTORY ${UI_DIR})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ui/file_browser.txt.in ${UI_DIR}/file_browser.txt @ONLY)
add_test(NAME ui_file_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${UI_DIR}/file_browser.txt
  WORKING_DIRECTORY ${UI_DIR})
set_tests_properties(ui_file_browser PROPERTIES TIMEOUT 300)

# BVH motion capture retargeted onto RobotExpressive, and shown alone as a stick figure.
set(UI_DIR ${CMAKE_CURRENT_BINARY_DIR}/ui/motion)
file(MAKE_DIRECTORY ${UI_DIR})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ui/motion.txt.in ${UI_DIR}/motion.txt @ONLY)
add_test(NAME ui_motion
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_script.sh $<TARGET_FILE:skinlab> ${UI_DIR}/motion.txt
          ${SKINLAB_SHARED}/assets/RobotExpressive/RobotExpressive.glb
  WORKING_DIRECTORY ${UI_DIR})
set_tests_properties(ui_motion PROPERTIES TIMEOUT 300)

# Real X input: xdotool drives the pointer over the window.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/real_input)
add_test(NAME ui_real_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/real_input.sh $<TARGET_FILE:skinlab>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/real_input)
set_tests_properties(ui_real_input PROPERTIES TIMEOUT 300)
# Panel widths, window size and recent files persist between runs.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/layout)
add_test(NAME ui_layout_persists
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/layout.sh $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/assets/Fox/Fox.glb
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/layout)
set_tests_properties(ui_layout_persists PROPERTIES TIMEOUT 300)

# Autosaved weights are offered at the next start.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/recovery)
add_test(NAME ui_recovery
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/recovery.sh $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/assets/CesiumMan/CesiumMan.glb
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/recovery)
set_tests_properties(ui_recovery PROPERTIES TIMEOUT 300)

# Save asks before replacing a model file that changed on disk since it was loaded.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/source_changed)
add_test(NAME ui_source_changed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/source_changed.sh $<TARGET_FILE:skinlab> ${SKINLAB_SHARED}/assets/CesiumMan/CesiumMan.glb
          ${SKINLAB_SHARED}/assets/RiggedSimple/RiggedSimple.glb
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/source_changed)
set_tests_properties(ui_source_changed PROPERTIES TIMEOUT 300)

# An idle viewer uses < 2% of one core (it waits for events instead of redrawing).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/idle_cpu)
add_test(NAME ui_idle_cpu COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/idle_cpu.sh $<TARGET_FILE:skinlab> 10 2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ui/idle_cpu)
set_tests_properties(ui_idle_cpu PROPERTIES TIMEOUT 300)

# `xvfb-run -a` picks a free display by looking for lock files, which races when two start at
# once: the window tests take turns.
set_tests_properties(ui_candy_wrapper ui_shared_model ui_ik_and_files ui_file_browser ui_real_input
                     ui_layout_persists ui_paint ui_recovery ui_autoweights ui_grid_views ui_source_changed ui_sweep
                     ui_idle_cpu ui_gizmo_translate ui_gizmo_axis ui_gizmo_views ui_gizmo_views_scale2 ui_select
                     PROPERTIES RESOURCE_LOCK xvfb)

# The WebP texture test encodes its image with libwebp itself.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP_FOR_TESTS REQUIRED IMPORTED_TARGET libwebp)
target_link_libraries(webp_texture_test PRIVATE PkgConfig::WEBP_FOR_TESTS)
