# coart::svg — SVG art to pixels with QtSvg (no widgets), for the studio and for the CLI's character loading, so
# the command-line tool does not link the widget library.
add_library(coart_svg STATIC SvgRasterizer.h SvgRasterizer.cpp)
add_library(coart::svg ALIAS coart_svg)
target_link_libraries(coart_svg PUBLIC coart::core Qt6::Gui Qt6::Svg)
coart_target_warnings(coart_svg)

# coart::ui — the studio's widgets. Uses core and db; no SQL strings.
add_library(coart_ui STATIC)
add_library(coart::ui ALIAS coart_ui)
set_target_properties(coart_ui PROPERTIES AUTOMOC ON)
target_link_libraries(coart_ui PUBLIC coart::core coart::db coart::svg Qt6::Widgets Qt6::Gui)
coart_target_warnings(coart_ui)
target_sources(coart_ui PRIVATE
  MainWindow.h MainWindow.cpp
  StudioPrompts.h StudioPrompts.cpp
  RecentProjects.h RecentProjects.cpp
  ProgressTask.h ProgressTask.cpp
  ProjectTree.h ProjectTree.cpp
  FileMenu.h FileMenu.cpp
  StudioScreenshot.h StudioScreenshot.cpp)
