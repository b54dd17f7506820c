target_sources(coart_core PRIVATE
  RegionClassifier.h RegionClassifier.cpp
  ToyEvaluation.h ToyEvaluation.cpp)
