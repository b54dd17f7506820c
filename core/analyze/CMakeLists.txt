target_sources(coart_core PRIVATE
  RegionClassifier.h RegionClassifier.cpp
  ToyEvaluation.h ToyEvaluation.cpp
  CoarticulationSeparation.h CoarticulationSeparation.cpp
  FrameAnalyzer.h FrameAnalyzer.cpp
  Evaluation.h Evaluation.cpp
  TemporalFilter.h TemporalFilter.cpp
  Curves.h Curves.cpp)
