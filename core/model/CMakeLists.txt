target_sources(coart_core PRIVATE
  CanonicalFace.h
  FaceTemplate.h FaceTemplate.cpp
  TemplateJson.h TemplateJson.cpp
  RegionMask.h RegionMask.cpp
  RegionSampler.h RegionSampler.cpp
  RegionModel.h RegionModel.cpp
  HeadPose.h
  SessionManifest.h SessionManifest.cpp
  TruthCsv.h TruthCsv.cpp
  ActorModel.h
  FrameRange.h)
