# core/toy — test-and-demo code above the engine: the toy classifier evaluation (`coart demo`, tests, benchmarks)
# and the toy actor model, character and video the db tests and benchmarks share. Not part of coart::core.
coart_core_module(toy DEPS io model train render synth SOURCES
  ToyEvaluation.h ToyEvaluation.cpp
  ToyFixtures.h)
