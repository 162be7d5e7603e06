# Quality measures of docs/QUALITY.md and the known filters that make reference pairs, shared by
# `analogies eval`, `analogies bench` and the tests.
add_library(analogies_eval STATIC metrics.cpp video_metrics.cpp clip_quality.cpp known_filters.cpp style_quality.cpp
  structure_quality.cpp)
target_include_directories(analogies_eval PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_eval PUBLIC ${OpenCV_LIBS} analogies_engine PRIVATE project_warnings)
