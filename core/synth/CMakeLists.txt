target_sources(coart_core PRIVATE
  ToyRegion.h ToyRegion.cpp)
