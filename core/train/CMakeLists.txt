target_sources(coart_core PRIVATE
  Pca.h Pca.cpp
  FastIca.h FastIca.cpp
  SignatureBasis.h SignatureBasis.cpp
  BoundedGesture.h BoundedGesture.cpp
  ActorTrainer.h ActorTrainer.cpp
  RoiProposal.h RoiProposal.cpp
  SessionLoader.h SessionLoader.cpp)
