find_package(GTest REQUIRED)
include(GoogleTest)

# Real footage and photos, fetched from Debian packages by scripts/setup.sh (scripts/fetch_test_data.sh):
# every build reads the same files, and no other folder.
set(ANALOGIES_TEST_DATA_DIR "${CMAKE_SOURCE_DIR}/tests/data/debian")

# The quality measurements run the engine on larger frames: the sanitizer passes of scripts/test.sh
# leave them out (-DANALOGIES_QUALITY_TESTS=OFF), and so need not build them.
option(ANALOGIES_QUALITY_TESTS "build tests/quality" ON)

add_library(test_support STATIC support/test_data.cpp support/thread_backend.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(test_support PUBLIC GTest::gtest ${OpenCV_LIBS} analogies_io analogies_style PRIVATE analogies_cli_options
                      project_warnings)
# On its one file: the precompiled headers below are shared with targets that lack the macro.
set_source_files_properties(support/test_data.cpp PROPERTIES COMPILE_DEFINITIONS
                            "ANALOGIES_TEST_DATA_DIR=\"${ANALOGIES_TEST_DATA_DIR}\";ANALOGIES_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
target_compile_definitions(test_support PUBLIC ANALOGIES_STYLES_DIR="${CMAKE_SOURCE_DIR}/styles")

# The tests' own code at -O1 in Release (-O3 costs its compile about a third more); the code under
# test, in the libraries, keeps its -O3.
target_compile_options(test_support PUBLIC $<$<CONFIG:Release>:-O1>)
# Their common heavy headers, compiled once (where no ccache would lose its hits by it).
if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
  target_precompile_headers(test_support PRIVATE <gtest/gtest.h> <opencv2/core.hpp> <opencv2/imgproc.hpp>
                            <opencv2/imgcodecs.hpp> <filesystem> <regex> <string> <vector>)
endif()

# Each executable's tests carry its name as a ctest label (unit, quality, cli, pipeline, threads),
# so that the sanitizer passes of scripts/test.sh can choose: ctest -L threads.
function(analogies_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE test_support analogies_engine analogies_eval analogies_io
                        flann::flann_cpp PkgConfig::LZ4 GTest::gtest_main project_warnings)
  if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
    target_precompile_headers(${name} REUSE_FROM test_support)
  endif()
  string(REPLACE "_tests" "" label ${name})
  # Prepared styles are kept in the build folder, not in the user's cache.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS ${label}
                       ENVIRONMENT "ANALOGIES_CACHE=${CMAKE_BINARY_DIR}/test-style-cache")
endfunction()

analogies_test(unit_tests
  unit/color_test.cpp
  unit/pyramid_test.cpp
  unit/features_test.cpp
  unit/kappa_test.cpp
  unit/pca_test.cpp
  unit/huge_pages_test.cpp
  unit/ann_index_test.cpp
  unit/style_model_test.cpp
  unit/style_cache_test.cpp
  unit/determinism_test.cpp
  unit/motion_test.cpp
  unit/temporal_test.cpp
  unit/style_settings_test.cpp
  unit/settings_test.cpp
  unit/label_map_test.cpp
  unit/style_quality_test.cpp
  unit/structure_quality_test.cpp
  unit/structure_test.cpp
  unit/latency_histogram_test.cpp
  unit/y4m_test.cpp
  unit/image_sequence_test.cpp
  unit/still_image_test.cpp
  unit/still_codecs_test.cpp
  unit/picture_grid_test.cpp
  unit/detail_upsampler_test.cpp
  unit/working_size_governor_test.cpp
  unit/virtual_camera_format_test.cpp
  unit/camera_modes_test.cpp
  unit/shot_cuts_test.cpp
)
target_link_libraries(unit_tests PRIVATE analogies_video)
target_compile_definitions(unit_tests PRIVATE ANALOGIES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(ANALOGIES_QUALITY_TESTS)
  analogies_test(quality_tests
    quality/learned_filters_test.cpp
    quality/texture_by_numbers_test.cpp
    quality/motion_test.cpp
    quality/temporal_quality_test.cpp
    quality/styles_test.cpp
    quality/faces_test.cpp
    quality/keyframes_test.cpp
  )
  target_compile_definitions(quality_tests PRIVATE ANALOGIES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
analogies_test(cli_tests support/cli_runner.cpp support/media_probe.cpp cli/image_command_test.cpp
               cli/video_command_test.cpp cli/video_audio_test.cpp cli/bad_input_test.cpp
               cli/style_command_test.cpp cli/output_safety_test.cpp cli/full_disk_test.cpp cli/video_tags_test.cpp
               cli/eval_command_test.cpp cli/stream_command_test.cpp cli/bench_command_test.cpp cli/conventions_test.cpp
               cli/keyframes_command_test.cpp cli/hand_off_test.cpp)
target_compile_definitions(cli_tests PRIVATE ANALOGIES_EXE="$<TARGET_FILE:analogies>"
                                             ANALOGIES_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             ANALOGIES_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_tests analogies)

analogies_test(pipeline_tests support/cli_runner.cpp live/live_command_test.cpp live/gui_test.cpp
               live/virtual_camera_test.cpp live/keyframes_test.cpp)
target_link_libraries(pipeline_tests PRIVATE analogies_video analogies_ui)
target_compile_definitions(pipeline_tests PRIVATE ANALOGIES_EXE="$<TARGET_FILE:analogies>"
                                                  ANALOGIES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pipeline_tests analogies)

# The live pipeline's, the engine's and analogies video's threads in process, without the executable: what the
# ThreadSanitizer pass builds and runs (its runCli is not called).
analogies_test(threads_tests support/cli_runner.cpp live/pipeline_test.cpp live/engine_threads_test.cpp
               live/live_controller_test.cpp live/frame_queues_test.cpp)
target_link_libraries(threads_tests PRIVATE analogies_video analogies_controller)
target_compile_definitions(threads_tests PRIVATE ANALOGIES_EXE="$<TARGET_FILE:analogies>"
                                                 ANALOGIES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The installed tree (moved after cmake --install) and the Debian package (cpack), each run from a
# temporary folder outside the checkout: ctest -L install.
add_test(NAME Install.MovedPrefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME Install.DebianPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(Install.MovedPrefix Install.DebianPackage PROPERTIES LABELS install TIMEOUT 120
                     ENVIRONMENT "ANALOGIES_CACHE=${CMAKE_BINARY_DIR}/test-style-cache")
