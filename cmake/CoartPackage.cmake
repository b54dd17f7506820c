# `make package` (Makefile) → build/coart-studio_VERSION_ARCH.deb, with CPack's DEB generator: the install rules of
# cmake/CoartInstall.cmake under /usr, dependencies from dpkg-shlibdeps plus what is loaded at run time rather than
# linked (dlib's landmark model, Qt's platform plugins, the GStreamer plugins Qt Multimedia needs), and the files
# Debian policy asks of every package (copyright, a compressed changelog), so lintian finds no errors.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "coart-studio")
# The one version (cmake/CoartVersion.cmake): with the git revision from a checkout, in a form dpkg accepts.
set(CPACK_PACKAGE_VERSION "${COART_FULL_VERSION}")
set(CPACK_PACKAGE_VENDOR "The CoArt Studio developers")
set(CPACK_PACKAGE_CONTACT "CoArt Studio maintainers <maintainers@users.noreply.coartstudio.example>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "drive 2D characters from a performer's face")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${COART_HOMEPAGE}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: the landmark model, the xcb platform plugin, the
# multimedia backend's plugins (Qt Multimedia crashes without them) and Qt's SVG icon engine.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libdlib-data, qt6-qpa-plugins, gstreamer1.0-plugins-base, gstreamer1.0-plugins-good")
# PocketSphinx's US-English model is read at run time too, by the lip-sync's default recognizer (`coart lipsync`,
# `--lipsync`): without it they stop with a message naming the package. A recommendation, which apt installs by
# default, so that a system without lip-sync can leave its 24 MB (37 MB installed) out.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xdg-utils, pocketsphinx-en-us")
# CPack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY first (the synopsis), indents these lines and makes the empty ones
# Debian's " ." paragraph breaks.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "CoArt Studio animates hand-drawn 2D characters with a performer's face. An
artist draws a neutral face and a few drawings per region of it; an actor
records a short training session of nine gestures; from then on a video, a
camera or a live stream of that actor moves the character region by region.

The studio has a character editor, a training wizard, a live preview with
meters and curves per muscle, and a take player; the command line, coart,
does everything the studio does: muscle curves as CSV, rendered video,
character packs for game engines and live OSC/VMC output for 3D rigs.

Version ${COART_FULL_VERSION}.")

# Debian's documentation files: the copyright file and the changelog, compressed as policy wants (gzip -9n: no
# name or time stamp inside, so the package is reproducible).
set(debdoc "${PROJECT_BINARY_DIR}/debian-doc")
file(MAKE_DIRECTORY "${debdoc}")
configure_file("${PROJECT_SOURCE_DIR}/dist/debian/changelog.in" "${debdoc}/changelog" @ONLY)
add_custom_command(OUTPUT "${debdoc}/changelog.gz"
  COMMAND gzip -9n -c "${debdoc}/changelog" > "${debdoc}/changelog.gz"
  DEPENDS "${debdoc}/changelog"
  COMMENT "Compressing the Debian changelog")
add_custom_target(coart_debian_doc ALL DEPENDS "${debdoc}/changelog.gz")
install(FILES "${PROJECT_SOURCE_DIR}/dist/debian/copyright" "${debdoc}/changelog.gz"
  DESTINATION share/doc/coart-studio)

include(CPack)
