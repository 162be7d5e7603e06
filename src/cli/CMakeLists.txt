# Argument parsing and the options the subcommands share (a library of its own for the fuzz targets).
add_library(analogies_cli_options STATIC args.cpp options.cpp install_paths.cpp)
target_include_directories(analogies_cli_options PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_cli_options PUBLIC analogies_engine analogies_io analogies_style PRIVATE project_warnings)

add_executable(analogies
  main.cpp
  cmd_image.cpp
  cmd_video.cpp
  cmd_eval.cpp
  cmd_live.cpp
  cmd_bench.cpp
  cmd_bench_quality.cpp
  cmd_bench_video.cpp
  cmd_bench_compare.cpp
  bench_baseline.cpp
  cmd_style.cpp
  cmd_labels.cpp
  cmd_keyframes.cpp
  keyframe_files.cpp
  interrupt.cpp
  progress.cpp
  progress_report.cpp
  summary.cpp
)
target_link_libraries(analogies PRIVATE analogies_cli_options analogies_engine analogies_io analogies_eval
                      analogies_video analogies_ui project_warnings)
set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS ANALOGIES_VERSION="${PROJECT_VERSION}")
set_target_properties(analogies PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
