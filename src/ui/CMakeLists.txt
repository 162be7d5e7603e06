# What the live window does, without GL: the controller, the gallery, keyframes, made styles.
add_library(analogies_controller STATIC style_gallery.cpp painting_style.cpp live_keyframes.cpp live_controller.cpp)
target_include_directories(analogies_controller PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_controller PUBLIC analogies_video analogies_style PRIVATE analogies_io project_warnings)

# The live window: GLFW, OpenGL 3.3 core, Dear ImGui (Debian's libimgui-dev, through pkg-config).
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(analogies_ui STATIC frame_renderer.cpp thumbnails.cpp panels.cpp live_window.cpp)
target_include_directories(analogies_ui PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(analogies_ui PUBLIC analogies_controller PRIVATE PkgConfig::IMGUI glfw OpenGL::GL analogies_io project_warnings)
