cmake_minimum_required(VERSION 3.20)
project(analogies VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Sanitizer build types the tests can use: -DCMAKE_BUILD_TYPE=Asan (ASan + UBSan) or Tsan. -g1: the
# line tables that a sanitizer's report names file:line from, without the rest (a fifth of the compile).
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")
set(CMAKE_CXX_FLAGS_TSAN "-O1 -g1 -fsanitize=thread")
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread")

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video photo objdetect)
find_package(flann 1.9 REQUIRED)
# PNG and JPEG without OpenCV's imgcodecs, which loads GDAL (src/io/still_codecs.hpp).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# FFmpeg's own libraries, for the audio that OpenCV's video writer leaves out.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswresample libswscale)

# __FILE__ (in OpenCV's CV_Assert messages) as src/..., not this checkout's path: the executable
# carries no source path, and finds its data at run time (src/cli/install_paths.hpp).
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)

# Where there is no compiler launcher, files are compiled eight to a batch (a unity build): a
# batch parses OpenCV's and the standard library's headers once for its eight files. From
# scratch on 2 cores that takes a third off: ASan 276 -> 182 s. A ccache keeps file-by-file
# builds, whose hits a batch would lose; -DCMAKE_UNITY_BUILD=OFF asks for them anyway.
if(NOT CMAKE_CXX_COMPILER_LAUNCHER AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(src/engine)
add_subdirectory(src/io)
add_subdirectory(src/style)
add_subdirectory(src/eval)
add_subdirectory(src/video)
add_subdirectory(src/ui)
add_subdirectory(src/cli)
add_subdirectory(packaging)

# OpenCV's core headers compiled once per large target instead of once per file (about 1 s of
# each file's 1.5 to 6 s), where there is no compiler launcher: a ccache would miss on them.
if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
  foreach(target analogies_engine analogies_io analogies_video analogies-full)
    target_precompile_headers(${target} PRIVATE <opencv2/core.hpp> <opencv2/imgproc.hpp> <string> <vector>)
  endforeach()
endif()

# Fuzz targets (libFuzzer): configure with clang++ and -fsanitize=fuzzer-no-link; see scripts/fuzz.sh.
option(ANALOGIES_FUZZ "build the libFuzzer targets in tests/fuzz" OFF)
if(ANALOGIES_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
