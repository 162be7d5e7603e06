# Quality measures of QUALITY.md, shared by `analogies eval`, the benchmarks and the tests.
add_library(analogies_eval STATIC metrics.cpp)
target_include_directories(analogies_eval PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_eval PUBLIC ${OpenCV_LIBS} PRIVATE analogies_engine project_warnings)
