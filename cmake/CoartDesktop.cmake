# Desktop integration (dist/): what makes CoArt Studio an application of the desktop, installed beside the programs.
#   share/applications/org.coartstudio.CoArtStudio.desktop     the menu entry; opens .coart projects and art files
#   share/metainfo/org.coartstudio.CoArtStudio.metainfo.xml    AppStream (software centres)
#   share/mime/packages/org.coartstudio.CoArtStudio.xml        application/x-coart-project, by content
#   share/icons/hicolor/{scalable,16x16…512x512}/apps/          the icon: the SVG and PNGs rendered at build time
#   share/man/man1/coart.1.gz, coart-studio.1.gz                from the programs' --help (help2man)
#   share/bash-completion/completions/coart
set(COART_APP_ID "org.coartstudio.CoArtStudio")
set(COART_HOMEPAGE "https://coart-studio.example.org" CACHE STRING "The project's home page (AppStream, the package)")
set(COART_SCREENSHOT_BASE "${COART_HOMEPAGE}/docs/images" CACHE STRING
    "Where the AppStream screenshots (docs/images/*.png) are published")
set(COART_RELEASE_DATE "2026-12-22" CACHE STRING "The date of this release (AppStream)")
set(dist "${PROJECT_SOURCE_DIR}/dist")
configure_file("${dist}/${COART_APP_ID}.metainfo.xml.in" "${COART_STAGE_DATA}/../metainfo/${COART_APP_ID}.metainfo.xml" @ONLY)

install(FILES "${dist}/${COART_APP_ID}.desktop" DESTINATION share/applications)
install(FILES "${PROJECT_BINARY_DIR}/share/metainfo/${COART_APP_ID}.metainfo.xml" DESTINATION share/metainfo)
install(FILES "${dist}/${COART_APP_ID}.mime.xml" DESTINATION share/mime/packages RENAME "${COART_APP_ID}.xml")
install(FILES "${dist}/${COART_APP_ID}.svg" DESTINATION share/icons/hicolor/scalable/apps)
install(FILES "${dist}/coart.bash-completion" DESTINATION share/bash-completion/completions RENAME coart)

# The icon's PNG sizes, rendered from the SVG by the studio's rasteriser.
add_executable(coart-render-icon "${dist}/RenderIcon.cpp")
# A build tool: it writes the icons with OpenCV's imwrite directly.
target_link_libraries(coart-render-icon PRIVATE coart::svg opencv_imgcodecs)
set_target_properties(coart-render-icon PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tools")
coart_target_warnings(coart-render-icon)
set(COART_ICON_SIZES 16 24 32 48 64 128 256 512)
set(icons "")
foreach(size IN LISTS COART_ICON_SIZES)
  set(dir "${PROJECT_BINARY_DIR}/share/icons/hicolor/${size}x${size}/apps")
  set(png "${dir}/${COART_APP_ID}.png")
  add_custom_command(OUTPUT "${png}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${dir}"
    COMMAND coart-render-icon "${dist}/${COART_APP_ID}.svg" ${size} "${png}"
    DEPENDS coart-render-icon "${dist}/${COART_APP_ID}.svg"
    COMMENT "Rendering the ${size}x${size} icon" VERBATIM)
  list(APPEND icons "${png}")
  install(FILES "${png}" DESTINATION "share/icons/hicolor/${size}x${size}/apps")
endforeach()
add_custom_target(coart_icons ALL DEPENDS ${icons})

# Man pages from the programs' own --help and --version, so they say what the programs do. help2man is in
# `make package`'s Debian packages; without it the pages are left out (with a message), not the build.
find_program(HELP2MAN help2man)
find_program(GZIP gzip)
if(HELP2MAN AND GZIP)
  set(mans "")
  foreach(prog coart coart-studio)
    if(prog STREQUAL "coart")
      set(name "drive 2D characters from a performer's face (command line)")
      set(version_arg "")
    else()
      set(name "drive 2D characters from a performer's face (the studio)")
      # The studio's --version says "CoArt Studio 0.1.0", whose first word help2man would take for the program's
      # name (a page titled COART(1), named "CoArt"); given the version, it names the page after the executable.
      set(version_arg "--version-string=${COART_FULL_VERSION}")
    endif()
    set(man "${PROJECT_BINARY_DIR}/share/man/man1/${prog}.1")
    # The studio's --help needs no display: QT_QPA_PLATFORM=offscreen keeps a build machine without X working.
    add_custom_command(OUTPUT "${man}.gz"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${PROJECT_BINARY_DIR}/share/man/man1"
      COMMAND "${CMAKE_COMMAND}" -E env QT_QPA_PLATFORM=offscreen
              "${HELP2MAN}" --no-info --locale=C.UTF-8 --section=1 --name=${name}
              --include=${dist}/${prog}.h2m ${version_arg} --output=${man} $<TARGET_FILE:${prog}>
      COMMAND "${GZIP}" -9nf "${man}"
      DEPENDS ${prog} "${dist}/${prog}.h2m"
      COMMENT "Writing the man page ${prog}(1) (help2man)" VERBATIM)
    list(APPEND mans "${man}.gz")
    install(FILES "${man}.gz" DESTINATION share/man/man1)
  endforeach()
  add_custom_target(coart_man ALL DEPENDS ${mans})
else()
  message(STATUS "help2man or gzip not found: no man pages (make deps installs help2man)")
endif()
