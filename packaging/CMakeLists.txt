# Installing (cmake --install build --prefix ~/.local) and the Debian package (cd build && cpack -G DEB).
# The executable finds its data at run time in ../share/analogies from its own folder
# (src/cli/install_paths.hpp), so the installed tree can be moved as a whole.
include(GNUInstallDirs)
set(data_dir ${CMAKE_INSTALL_DATADIR}/analogies)
install(TARGETS analogies analogies-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/styles ${PROJECT_SOURCE_DIR}/shaders DESTINATION ${data_dir})
install(FILES ${PROJECT_SOURCE_DIR}/recordings/demo.mp4 ${PROJECT_SOURCE_DIR}/recordings/demo.png
              ${PROJECT_SOURCE_DIR}/recordings/person.mp4
              ${PROJECT_SOURCE_DIR}/recordings/NOTICE.md DESTINATION ${data_dir}/recordings)
install(FILES ${PROJECT_SOURCE_DIR}/README.md copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME analogies)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "analogies maintainers <maintainers@users.noreply.analogies.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "video filter that learns a painting style from one example pair")
set(CPACK_PACKAGE_DESCRIPTION
    "Given a photo A and the same photo painted or filtered, A', analogies learns
the filter and applies it to a new image, video or camera, with temporal
coherence (Image Analogies, Hertzmann et al. 2001, and its video extension by
Hashimoto, Johan and Nishita, 2003). Bundled: eight styles made from
public-domain paintings, a live preview window and a demo clip.")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the libraries the executable links (dpkg-shlibdeps)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")  # an OpenGL driver for the live window
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # analogies_VERSION_ARCH.deb
set(CPACK_STRIP_FILES ON)
include(CPack)
