# coart::ui — the studio's widgets. Uses core and db; no SQL strings.
add_library(coart_ui STATIC)
add_library(coart::ui ALIAS coart_ui)
set_target_properties(coart_ui PROPERTIES AUTOMOC ON)
target_link_libraries(coart_ui PUBLIC coart::core coart::art coart::db coart::svg coart::pipeline Qt6::Widgets Qt6::Gui Qt6::Charts)
coart_target_warnings(coart_ui)
target_sources(coart_ui PRIVATE
  MainWindow.h MainWindow.cpp
  StudioPrompts.h StudioPrompts.cpp
  RecentProjects.h RecentProjects.cpp
  ProgressTask.h ProgressTask.cpp
  ProjectTree.h ProjectTree.cpp
  FileMenu.h FileMenu.cpp
  StudioScreenshot.h StudioScreenshot.cpp
  ProjectDocument.h ProjectDocument.cpp
  ProjectTreeModel.h ProjectTreeModel.cpp
  ImageConvert.h ImageConvert.cpp
  StateSlot.h StateSlot.cpp
  DiscretisationEditor.h DiscretisationEditor.cpp
  PosePreview.h PosePreview.cpp
  RegionView.h RegionView.cpp
  RegionEditor.h RegionEditor.cpp
  CharacterEditor.h CharacterEditor.cpp
  CharacterImports.h CharacterImports.cpp
  commands/DocumentCommand.h commands/DocumentCommand.cpp
  commands/CharacterCommands.h commands/CharacterCommands.cpp
  commands/EntityCommands.h commands/EntityCommands.cpp
  commands/TakeCommands.h commands/TakeCommands.cpp
  LivePlot.h LivePlot.cpp
  LivePreview.h LivePreview.cpp
  TakePlayer.h TakePlayer.cpp
  ClipFramePicker.h ClipFramePicker.cpp)
