# core/lipsync — the voice drives the mouth: voice activity, phoneme recognition (PocketSphinx, or the
# language-independent phonetic recogniser), the transcript's correction, and the mouth cues (Preston Blair's
# Ⓐ–Ⓗ, Ⓧ) with their timing rules, in Rhubarb Lip Sync's file formats. PocketSphinx is private.
coart_core_module(lipsync DEPS audio
  PRIVATE_LIBS PocketSphinx::pocketsphinx
  SOURCES
  MouthShape.h MouthShape.cpp
  MouthCue.h MouthCue.cpp
  TimedPhone.h
  PhoneShapes.h PhoneShapes.cpp
  SpeechFrames.h SpeechFrames.cpp
  VoiceActivityDetector.h VoiceActivityDetector.cpp
  PhoneRecognizer.h PhoneRecognizer.cpp
  PhoneticRecognizer.h PhoneticRecognizer.cpp
  PocketSphinxRecognizer.h PocketSphinxRecognizer.cpp
  DialogAligner.h DialogAligner.cpp
  MouthCueBuilder.h MouthCueBuilder.cpp
  MouthCueFile.h MouthCueFile.cpp
  MouthCueEdits.h MouthCueEdits.cpp
  LipSync.h LipSync.cpp)
