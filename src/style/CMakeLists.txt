# A style kept on disk: its folder (the pair, style.ini, thumbnail, notice) and the cache of
# prepared style models.
add_library(analogies_style STATIC style_settings.cpp style_folder.cpp style_cache.cpp)
target_include_directories(analogies_style PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_style PUBLIC analogies_engine analogies_io PRIVATE project_warnings)
