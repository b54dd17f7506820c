# coart::db — the project file (*.coart, SQLite). All the SQL of the project lives here; no Qt at all.
add_library(coart_db STATIC)
add_library(coart::db ALIAS coart_db)
# zlib: MatrixBlob's and the clips' CRC-32.
target_link_libraries(coart_db PUBLIC coart::core PRIVATE SQLite::SQLite3 ZLIB::ZLIB)
coart_target_warnings(coart_db)
target_sources(coart_db PRIVATE
  SqliteVersion.h SqliteVersion.cpp
  ActorModels.h ActorModels.cpp
  ActorModelCodec.h ActorModelCodec.cpp
  BlobTable.h BlobTable.cpp
  ActorPack.h ActorPack.cpp
  Sqlite.h Sqlite.cpp
  FileLocks.h FileLocks.cpp
  Schema.h Schema.cpp
  MatrixBlob.h MatrixBlob.cpp
  Project.h Project.cpp
  ActorStore.h ActorStore.cpp
  ClipStore.h ClipStore.cpp
  ModelStore.h ModelStore.cpp
  CharacterStore.h CharacterStore.cpp
  CharacterTransfer.h CharacterTransfer.cpp
  TakeStore.h TakeStore.cpp
  CharacterEdits.h CharacterEdits.cpp
  ProjectEntities.h ProjectEntities.cpp
  TakeRecorder.h TakeRecorder.cpp
  TakeAudio.h TakeAudio.cpp
  TakeAudioVoice.h TakeAudioVoice.cpp
  WizardSessions.h WizardSessions.cpp)
# Samples extracted from an actor's stored clips (`coart character extract`, the studio's Suggest).
target_sources(coart_db PRIVATE VideoExtraction.h VideoExtraction.cpp)
