# The engine: images in, images and statistics out. No windows, files or pipeline threads: its
# parallel loops run on workers whose count the caller gives (workers.hpp).
add_library(analogies_engine STATIC
  workers.cpp
  detail_upsampler.cpp
  color.cpp
  pyramid.cpp
  huge_pages.cpp
  features.cpp
  pca.cpp
  ann_index.cpp
  content_hash.cpp
  model_stream.cpp
  style_model.cpp
  style_model_store.cpp
  best_match.cpp
  output.cpp
  image_analogy.cpp
  motion.cpp
  level_synthesis.cpp
  temporal_synthesizer.cpp
  shot_cuts.cpp
  painting_pair.cpp
  label_map.cpp
  structure.cpp
  keyframes.cpp
  settings.cpp
  number_text.cpp
)
target_include_directories(analogies_engine PUBLIC ${CMAKE_SOURCE_DIR}/src)
# No fused multiply-add behind the code's back: the SIMD clones (simd.hpp) and the baseline
# must round alike for the output to be the same on every machine.
target_compile_options(analogies_engine PRIVATE -ffp-contract=off)
target_link_libraries(analogies_engine
  PUBLIC opencv_core opencv_imgproc
  PRIVATE flann::flann_cpp PkgConfig::LZ4 project_warnings)
