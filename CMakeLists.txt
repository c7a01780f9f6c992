cmake_minimum_required(VERSION 3.25)
project(skinlab LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SKINLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKINLAB_TESTS "Build the tests" ON)
option(SKINLAB_BENCH "Build the benchmarks" ON)
# libFuzzer targets (fuzz/, scripts/fuzz): clang only, its own build folder (build-fuzz). Builds the
# core and the GL-free app formats with the fuzzer's coverage instrumentation and nothing else.
option(SKINLAB_FUZZ "Build the libFuzzer targets (clang) instead of the program" OFF)

if(SKINLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKINLAB_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every library gets coverage and the sanitizers; the fuzz targets add libFuzzer's main (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(SKINLAB_TESTS OFF)
  set(SKINLAB_BENCH OFF)
elseif(SKINLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(Threads REQUIRED)
# Sparse matrices for the cotangent Laplacian, sparse Cholesky for bone heat and BBW (Debian's
# libeigen3-dev, header-only; public because core/mesh/laplacian.h hands out Eigen matrices).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Compressed glTF meshes: Debian's libdraco-dev (KHR_draco_mesh_compression) and
# libmeshoptimizer-dev (EXT_meshopt_compression), used only inside src/core/gltf.
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)

# Core: GL-free. glm + tinygltf (tinygltf only inside src/core/gltf/*.cpp).
add_library(skin_core STATIC
  src/core/model.cpp
  src/core/avatar.cpp
  src/core/util/result.cpp
  src/core/util/text.cpp
  src/core/math/transform.cpp
  src/core/math/dual_quat.cpp
  src/core/math/polar.cpp
  src/core/math/euler.cpp
  src/core/gltf/tinygltf_impl.cpp
  src/core/gltf/safe_fs.cpp
  src/core/gltf/accessor_reader.cpp
  src/core/gltf/validate.cpp
  src/core/gltf/validate_data.cpp
  src/core/gltf/document_check.cpp
  src/core/gltf/glb_container.cpp
  src/core/gltf/import.cpp
  src/core/gltf/materials_import.cpp
  src/core/gltf/animation_import.cpp
  src/core/gltf/loader_callbacks.cpp
  src/core/gltf/decompress.cpp
  src/core/gltf/draco_decode.cpp
  src/core/gltf/meshopt_decode.cpp
  src/core/gltf/uncompress_document.cpp
  src/core/gltf/vrm.cpp
  src/core/gltf/file_types.cpp
  src/core/gltf/export.cpp
  src/core/gltf/save_edited.cpp
  src/core/gltf/new_data.cpp
  src/core/gltf/animation_export.cpp
  src/core/gltf/compact.cpp
  src/core/gltf/source_file.cpp
  src/core/rig/pose.cpp
  src/core/rig/facing.cpp
  src/core/rig/ik.cpp
  src/core/rig/joint_limits.cpp
  src/core/rig/two_bone_ik.cpp
  src/core/rig/limb_limits.cpp
  src/core/rig/pose_file.cpp
  src/core/doc/document.cpp
  src/core/paint/influences.cpp
  src/core/paint/parts.cpp
  src/core/paint/brush.cpp
  src/core/paint/mesh_ops.cpp
  src/core/paint/selection.cpp
  src/core/paint/computed_weights.cpp
  src/core/paint/mirror.cpp
  src/core/paint/point_locator.cpp
  src/core/weights/bones.cpp
  src/core/weights/envelope.cpp
  src/core/weights/heat.cpp
  src/core/weights/bbw.cpp
  src/core/weights/bbw_problem.cpp
  src/core/weights/box_qp.cpp
  src/core/weights/methods.cpp
  src/core/weights/bind_mesh.cpp
  src/core/doc/bind_edit.cpp
  src/core/doc/clip_edit.cpp
  src/core/anim/sample.cpp
  src/core/anim/keys.cpp
  src/core/anim/frame_rate.cpp
  src/core/anim/record.cpp
  src/core/motion/bvh.cpp
  src/core/motion/bvh_units.cpp
  src/core/motion/bvh_model.cpp
  src/core/motion/humanoid.cpp
  src/core/motion/humanoid_limits.cpp
  src/core/motion/joint_map.cpp
  src/core/motion/retarget.cpp
  src/core/motion/retarget_pairing.cpp
  src/core/motion/retarget_report.cpp
  src/core/skinning/redeform.cpp
  src/core/skinning/reference.cpp
  src/core/skinning/fast_dispatch.cpp
  src/core/skinning/fast_avx2.cpp
  src/core/skinning/fast_avx512.cpp
  src/core/skinning/palette.cpp
  src/core/skinning/method_registry.cpp
  src/core/skinning/lbs_method.cpp
  src/core/skinning/dqs_method.cpp
  src/core/skinning/cor_precompute.cpp
  src/core/skinning/cor_method.cpp
  src/core/skinning/delta_mush.cpp
  src/core/skinning/dm_method.cpp
  src/core/skinning/ddm_method.cpp
  src/core/skinning/ddm_kernel.cpp
  src/core/skinning/ddm_precompute.cpp
  src/core/skinning/skin_model.cpp
  src/core/skinning/influence_packing.cpp
  src/core/skinning/compare.cpp
  src/core/skinning/metrics.cpp
  src/core/skinning/sweep.cpp
  src/core/mesh/morph.cpp
  src/core/mesh/obj_writer.cpp
  src/core/mesh/measure.cpp
  src/core/mesh/bounds.cpp
  src/core/mesh/topology.cpp
  src/core/mesh/surface.cpp
  src/core/mesh/components.cpp
  src/core/mesh/laplacian.cpp
  src/core/mesh/implicit_smoothing.cpp
  src/core/mesh/raycast.cpp
  src/core/mesh/triangle_bvh.cpp
  src/core/rig/generate.cpp
  src/core/rig/large_rig.cpp
  src/core/model_info.cpp
)
target_include_directories(skin_core PUBLIC src)
target_include_directories(skin_core PRIVATE ${TINYGLTF_INCLUDE_DIR})
# Images stay encoded in core (the renderer decodes them), so tinygltf needs no stb here.
target_compile_definitions(skin_core PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_INCLUDE_STB_IMAGE TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE)
target_compile_definitions(skin_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(skin_core PUBLIC glm::glm Threads::Threads Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json draco::draco meshoptimizer::meshoptimizer)
# The SIMD kernels pick AVX2+FMA at run time; the rest stays baseline x86-64.
set_source_files_properties(src/core/skinning/fast_avx2.cpp src/core/skinning/fast_avx512.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
# Eigen's sparse solvers are unusably slow unoptimised: these stay optimised in Debug builds too.
set_source_files_properties(src/core/weights/heat.cpp src/core/weights/bbw.cpp src/core/weights/bbw_problem.cpp
                            src/core/weights/box_qp.cpp src/core/mesh/laplacian.cpp
                            src/core/skinning/ddm_precompute.cpp src/core/skinning/ddm_kernel.cpp
                            src/core/skinning/cor_precompute.cpp src/core/skinning/delta_mush.cpp
                            PROPERTIES COMPILE_OPTIONS "-O2")
# DDM's blocked triangular solves over many columns: the inner loops want vectorising.
set_source_files_properties(src/core/mesh/implicit_smoothing.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")

# The viewer's text formats (test scripts, settings): GL-free, so that the fuzzers link them alone.
add_library(skin_app_formats STATIC src/app/script.cpp src/app/settings.cpp)
target_link_libraries(skin_app_formats PUBLIC skin_core PRIVATE nlohmann_json::nlohmann_json)

if(SKINLAB_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src/render)
add_subdirectory(src/app)

# The headless commands, a library so that tests can run them in-process.
add_library(skin_cli STATIC src/cli/commands.cpp src/cli/render_command.cpp src/cli/view_command.cpp
  src/cli/weights_command.cpp src/cli/autoweights_command.cpp src/cli/bind_command.cpp src/cli/sweep_command.cpp src/cli/retarget_command.cpp src/cli/args.cpp
  src/cli/method_options.cpp)
target_link_libraries(skin_cli PUBLIC skin_core skin_render skin_viewer)
add_executable(skinlab src/main.cpp)
target_link_libraries(skinlab PRIVATE skin_cli)

if(SKINLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKINLAB_BENCH)
  add_subdirectory(bench)
endif()
