# Argument parsing and the options the subcommands share (a library of its own for the fuzz
# targets and the tests). Those of stills are objects, as io's still images are
# (src/io/CMakeLists.txt); analogies_cli_options adds those of videos.
add_library(analogies_cli_options_objects OBJECT args.cpp options.cpp install_paths.cpp printable.cpp)
target_include_directories(analogies_cli_options_objects PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_cli_options_objects PUBLIC analogies_engine analogies_stills analogies_style_objects
                      PRIVATE project_warnings)
add_library(analogies_cli_options STATIC video_options.cpp)
target_link_libraries(analogies_cli_options PUBLIC analogies_cli_options_objects analogies_style analogies_io
                      PRIVATE project_warnings)

# Two executables (hand_off.hpp): analogies-full runs every command; `analogies`, which users
# run, links no video library and no OpenCV image module, and hands the commands that need them
# to analogies-full.
set(still_commands cmd_image.cpp cmd_style.cpp progress.cpp progress_report.cpp)
add_executable(analogies-full
  main.cpp
  ${still_commands}
  cmd_video.cpp
  cmd_eval.cpp
  cmd_live.cpp
  cmd_bench.cpp
  cmd_bench_quality.cpp
  cmd_bench_video.cpp
  cmd_bench_compare.cpp
  bench_baseline.cpp
  cmd_labels.cpp
  cmd_keyframes.cpp
  keyframe_files.cpp
  interrupt.cpp
  summary.cpp
)
target_link_libraries(analogies-full PRIVATE analogies_cli_options analogies_engine analogies_io analogies_eval
                      analogies_video analogies_ui project_warnings)

add_executable(analogies main.cpp ${still_commands} hand_off.cpp not_in_this_executable.cpp)
target_compile_definitions(analogies PRIVATE ANALOGIES_HANDS_OFF)
target_link_libraries(analogies PRIVATE analogies_cli_options_objects analogies_style_objects analogies_stills
                      analogies_engine project_warnings)

set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS ANALOGIES_VERSION="${PROJECT_VERSION}")
set_target_properties(analogies analogies-full PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(analogies analogies-full)  # what it hands over must be there
