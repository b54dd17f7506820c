# coart::ui — the studio's widgets. Uses core and db; no SQL strings.
add_library(coart_ui STATIC)
add_library(coart::ui ALIAS coart_ui)
set_target_properties(coart_ui PROPERTIES AUTOMOC ON)
# coart::synth: the training wizard's reference pictures are the synthetic actor at each gesture's peak.
target_link_libraries(coart_ui PUBLIC coart::core coart::art coart::db coart::svg coart::pipeline coart::synth Qt6::Widgets Qt6::Gui Qt6::Charts)
coart_target_warnings(coart_ui)
target_sources(coart_ui PRIVATE
  MainWindow.h MainWindow.cpp
  StudioPrompts.h StudioPrompts.cpp
  NameOnlyIconProvider.h NameOnlyIconProvider.cpp
  NoticeBar.h NoticeBar.cpp
  UnmatchedLayersPanel.h UnmatchedLayersPanel.cpp
  WheelGuard.h WheelGuard.cpp
  RecentProjects.h RecentProjects.cpp
  StartPage.h StartPage.cpp
  OpenWithArt.h OpenWithArt.cpp
  ProgressTask.h ProgressTask.cpp
  ProjectTree.h ProjectTree.cpp
  FileMenu.h FileMenu.cpp
  StudioScreenshot.h StudioScreenshot.cpp
  ProjectDocument.h ProjectDocument.cpp
  ProjectTreeModel.h ProjectTreeModel.cpp
  ImageConvert.h ImageConvert.cpp
  AlignedPoints.h
  StateSlot.h StateSlot.cpp
  MouthShapesPane.h MouthShapesPane.cpp
  DiscretisationEditor.h DiscretisationEditor.cpp
  PosePreview.h PosePreview.cpp
  RegionView.h RegionView.cpp
  RegionEditor.h RegionEditor.cpp
  CharacterEditor.h CharacterEditor.cpp
  CharacterImports.h CharacterImports.cpp
  commands/DocumentCommand.h commands/DocumentCommand.cpp
  commands/CharacterCommands.h commands/CharacterCommands.cpp
  commands/MouthShapeCommand.h commands/MouthShapeCommand.cpp
  commands/SetTakeCuesCommand.h commands/SetTakeCuesCommand.cpp
  TakeSoundTrack.h TakeSoundTrack.cpp
  commands/EntityCommands.h commands/EntityCommands.cpp
  commands/WizardCommands.h commands/WizardCommands.cpp
  LivePlot.h LivePlot.cpp
  LivePreview.h LivePreview.cpp
  TakePlayer.h TakePlayer.cpp
  ClipFramePicker.h ClipFramePicker.cpp)
# The training-session wizard (issue 15).
target_sources(coart_ui PRIVATE
  wizard/TrainingWizard.h wizard/TrainingWizard.cpp
  wizard/WizardSession.h wizard/WizardSession.cpp
  wizard/VideoScrubber.h wizard/VideoScrubber.cpp
  wizard/FramingView.h wizard/FramingView.cpp
  wizard/ClipCapture.h wizard/ClipCapture.cpp
  wizard/RangeTimeline.h wizard/RangeTimeline.cpp
  wizard/ActuationPlot.h wizard/ActuationPlot.cpp
  wizard/ActorPage.h wizard/ActorPage.cpp
  wizard/SourcePage.h wizard/SourcePage.cpp
  wizard/ClipPage.h wizard/ClipPage.cpp
  wizard/CoarticulationPage.h wizard/CoarticulationPage.cpp
  wizard/ReviewPage.h wizard/ReviewPage.cpp
  wizard/RegionsPage.h wizard/RegionsPage.cpp
  wizard/TrainPage.h wizard/TrainPage.cpp
  wizard/ReportPage.h wizard/ReportPage.cpp
  wizard/WizardScreenshot.h wizard/WizardScreenshot.cpp)
