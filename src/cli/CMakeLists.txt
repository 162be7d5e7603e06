add_executable(analogies
  main.cpp
  args.cpp
  options.cpp
  cmd_image.cpp
  cmd_bench.cpp
  summary.cpp
)
target_link_libraries(analogies PRIVATE analogies_engine analogies_io analogies_eval project_warnings)
set_target_properties(analogies PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(analogies PRIVATE ANALOGIES_STYLES_DIR="${CMAKE_SOURCE_DIR}/styles")
