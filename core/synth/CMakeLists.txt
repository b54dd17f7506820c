# core/synth — the synthetic actor (test-and-demo code, not part of coart::core).
coart_core_module(synth DEPS io model SOURCES
  ToyRegion.h ToyRegion.cpp
  SynthRandom.h
  SynthIdentity.h SynthIdentity.cpp
  FaceGeometry.h FaceGeometry.cpp
  NeutralFace.h NeutralFace.cpp
  MuscleEffects.h MuscleEffects.cpp
  PoseTransform.h PoseTransform.cpp
  FaceRenderer.h FaceRenderer.cpp
  ContactSheet.h ContactSheet.cpp
  SmoothMotion.h SmoothMotion.cpp
  NaturalMotion.h NaturalMotion.cpp
  SessionGenerator.h SessionGenerator.cpp
  PerformanceGenerator.h PerformanceGenerator.cpp
  GesturePicture.h GesturePicture.cpp)
