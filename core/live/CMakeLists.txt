# core/live — live output of the muscle vector over OSC (liblo, linked privately: only OscSender.cpp includes it).
coart_core_module(live DEPS io lipsync model analyze PRIVATE_LIBS liblo::lo SOURCES
  OscEndpoint.h OscEndpoint.cpp
  BlendshapeMapping.h BlendshapeMapping.cpp
  BlendshapeMappingJson.h BlendshapeMappingJson.cpp
  VrmVisemes.h VrmVisemes.cpp
  OscSender.h OscSender.cpp
  FramePacer.h FramePacer.cpp)
