# core/face — face normalisation (paper §4): the landmark and marker aligners, lighting normalisation, the
# align job. dlib is linked privately and included by FaceLandmarker.cpp and its PredictorCache.cpp alone.
coart_core_module(face DEPS io model PRIVATE_LIBS dlib::dlib opencv_video SOURCES
  AlignJob.h AlignJob.cpp
  FaceAligner.h FaceAligner.cpp
  FaceLandmarker.h FaceLandmarker.cpp
  PredictorCache.h PredictorCache.cpp
  LandmarkAligner.h LandmarkAligner.cpp
  MarkerAligner.h MarkerAligner.cpp
  NeutralReference.h NeutralReference.cpp
  Lighting.h Lighting.cpp
  OneEuroFilter.h OneEuroFilter.cpp
  Transform2D.h Transform2D.cpp
  FramingHints.h FramingHints.cpp
  MouthOpening.h MouthOpening.cpp)
