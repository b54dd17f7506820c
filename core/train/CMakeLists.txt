# core/train — bounded gestures, region sampling into training sets, PCA/FastICA signature bases, the trainer.
coart_core_module(train DEPS io model face SOURCES
  Pca.h Pca.cpp
  FastIca.h FastIca.cpp
  SignatureBasis.h SignatureBasis.cpp
  BoundedGesture.h BoundedGesture.cpp
  IncidentalMotion.h IncidentalMotion.cpp
  SpeechSamples.h SpeechSamples.cpp
  OpeningCalibration.h OpeningCalibration.cpp
  CrossValidation.h CrossValidation.cpp
  GatedEntries.h GatedEntries.cpp
  ActorTrainer.h ActorTrainer.cpp
  RoiProposal.h RoiProposal.cpp
  SessionLoader.h SessionLoader.cpp
  GestureCheck.h GestureCheck.cpp)
