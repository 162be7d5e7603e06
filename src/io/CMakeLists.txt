# Reading and writing images and videos, with errors that name the file.
# Its still images' part (PNG and JPEG through libpng and libjpeg, image sequences' names, the
# checks every output gets) is compiled once, as objects that the `analogies` executable links
# without the rest (src/cli/hand_off.hpp), and that analogies_io holds with the rest.
add_library(analogies_stills OBJECT image_io.cpp still_codecs.cpp png_codec.cpp jpeg_codec.cpp partial_file.cpp
            file_roles.cpp output_names.cpp image_sequence.cpp picture_grid.cpp)
target_include_directories(analogies_stills PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_stills PUBLIC opencv_core opencv_imgproc analogies_engine
                      PRIVATE PNG::PNG JPEG::JPEG project_warnings)

add_library(analogies_io STATIC image_formats.cpp flow_io.cpp video_io.cpp frame_reader.cpp frame_sink.cpp y4m.cpp
            audio_mux.cpp audio_transcoder.cpp disk_reserve.cpp frame_spool.cpp keyframe_names.cpp
            video_decoder.cpp video_encoder.cpp video_tags.cpp mode_map.cpp)
target_link_libraries(analogies_io PUBLIC analogies_stills ${OpenCV_LIBS} analogies_engine
                      PRIVATE PkgConfig::FFMPEG project_warnings)
