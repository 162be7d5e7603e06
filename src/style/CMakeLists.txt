# A style kept on disk: its folder (the pair, style.ini, thumbnail, notice) and the cache of
# prepared style models. Objects, as io's still images are: the `analogies` executable links
# them with those alone, everything else through analogies_style with analogies_io.
add_library(analogies_style_objects OBJECT style_settings.cpp style_folder.cpp style_cache.cpp)
target_include_directories(analogies_style_objects PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_style_objects PUBLIC analogies_engine analogies_stills PRIVATE project_warnings)
add_library(analogies_style STATIC)
target_link_libraries(analogies_style PUBLIC analogies_style_objects analogies_io)
