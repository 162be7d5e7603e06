# Reading and writing images and videos, with errors that name the file.
add_library(analogies_io STATIC image_io.cpp image_sequence.cpp flow_io.cpp video_io.cpp frame_reader.cpp frame_sink.cpp y4m.cpp
            partial_file.cpp audio_mux.cpp audio_transcoder.cpp
            disk_reserve.cpp frame_spool.cpp keyframe_names.cpp file_roles.cpp video_decoder.cpp video_encoder.cpp video_tags.cpp
            mode_map.cpp picture_grid.cpp)
target_include_directories(analogies_io PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_io PUBLIC ${OpenCV_LIBS} analogies_engine PRIVATE PkgConfig::FFMPEG project_warnings)
