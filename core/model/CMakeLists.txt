# core/model — the face template, region masks and models, the actor model and its settings, and the classifier
# that evaluates a region model (eqs 2–4; used by training's cross-validation and by analysis).
coart_core_module(model DEPS io SOURCES
  CanonicalFace.h
  FaceTemplate.h FaceTemplate.cpp
  SpeechGesture.h SpeechGesture.cpp
  TemplateJson.h TemplateJson.cpp
  RegionMask.h RegionMask.cpp
  RegionSampler.h RegionSampler.cpp
  RegionModel.h RegionModel.cpp
  RegionClassifier.h RegionClassifier.cpp
  HeadPose.h
  SessionManifest.h SessionManifest.cpp
  SessionBuilder.h SessionBuilder.cpp
  TruthCsv.h TruthCsv.cpp
  TransformSmoothing.h TransformSmoothing.cpp
  MouthCalibration.h MouthCalibration.cpp
  ActorModel.h
  FrameRange.h)
