# What `cmake --install` puts where (FHS), and the same layout in the build tree, which is how the programs find
# their data from wherever they run (core/io/DataPaths.h: PREFIX/bin/coart reads PREFIX/share/coart-studio):
#
#   bin/coart, bin/coart-studio
#   share/coart-studio/characters/NAME/…           the bundled characters (characters/ of the source tree)
#   share/coart-studio/templates/default.json     the default template (`coart template default`, at build time)
#   share/doc/coart-studio/                       README, CHANGELOG, docs/ (user guide, CLI reference, formats)
#
# The paths are fixed, not GNUInstallDirs' variables: DataPaths finds the data one level above bin/, so a
# prefix that moved bin/ or share/ elsewhere would break the lookup it exists for.

set(COART_STAGE_DATA "${PROJECT_BINARY_DIR}/share/coart-studio")
set(COART_STAGE_DOC "${PROJECT_BINARY_DIR}/share/doc")

# The build tree as a prefix: build/bin/coart and build/tests/test_x read build/share/coart-studio, whose
# characters are the source tree's (a link, so an edit to the art shows without a rebuild).
file(MAKE_DIRECTORY "${COART_STAGE_DATA}/templates" "${COART_STAGE_DOC}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/characters" "${COART_STAGE_DATA}/characters" SYMBOLIC)
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/docs" "${COART_STAGE_DOC}/coart-studio" SYMBOLIC)

# Files the programs make for the package, at build time. coart_data is part of `all`, and of `make demo`'s
# targets (Makefile).
add_custom_command(OUTPUT "${COART_STAGE_DATA}/templates/default.json"
  COMMAND coart template default --out "${COART_STAGE_DATA}/templates/default.json"
  DEPENDS coart
  COMMENT "Writing the default template (coart template default)"
  VERBATIM)
add_custom_target(coart_data ALL DEPENDS "${COART_STAGE_DATA}/templates/default.json")

install(TARGETS coart coart-studio RUNTIME DESTINATION bin)
# characters/tools holds the script that drew pip: source, not data.
install(DIRECTORY characters/ DESTINATION share/coart-studio/characters PATTERN tools EXCLUDE)
install(FILES "${COART_STAGE_DATA}/templates/default.json" DESTINATION share/coart-studio/templates)
install(DIRECTORY docs/ DESTINATION share/doc/coart-studio)
install(FILES README.md CHANGELOG.md DESTINATION share/doc/coart-studio)


