# core/analyze — frames to muscle curves (paper §5): separation, smoothing, the stream analyser, curve export,
# and the voice's mouth cues joined to the curves (VoiceMouth).
coart_core_module(analyze DEPS io lipsync model face SOURCES
  CoarticulationSeparation.h CoarticulationSeparation.cpp
  FrameAnalyzer.h FrameAnalyzer.cpp
  OpeningFusion.h OpeningFusion.cpp
  Evaluation.h Evaluation.cpp
  BehaviourMetrics.h BehaviourMetrics.cpp
  TemporalFilter.h TemporalFilter.cpp
  Curves.h Curves.cpp
  OpenFaceCsv.h OpenFaceCsv.cpp
  StreamAnalyzer.h StreamAnalyzer.cpp
  CurvesExport.h CurvesExport.cpp
  CurvePlot.h CurvePlot.cpp
  VoiceMouth.h VoiceMouth.cpp)
