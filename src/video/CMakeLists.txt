# Frame sources (camera via V4L2, files), the recorder, the virtual camera (V4L2 output) and the
# live pipeline's threads.
find_package(Threads REQUIRED)
add_library(analogies_video STATIC latency_histogram.cpp frame_source.cpp camera_modes.cpp recorder.cpp yuyv.cpp v4l2_output_format.cpp v4l2_output.cpp
            virtual_camera.cpp live_pipeline.cpp working_size_governor.cpp)
target_include_directories(analogies_video PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_video PUBLIC analogies_engine analogies_io Threads::Threads PRIVATE project_warnings)
