# Frame sources (camera via V4L2, files), the recorder and the live pipeline's threads.
find_package(Threads REQUIRED)
add_library(analogies_video STATIC frame_source.cpp recorder.cpp live_pipeline.cpp)
target_include_directories(analogies_video PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_video PUBLIC analogies_engine analogies_io Threads::Threads PRIVATE project_warnings)
