target_sources(coart_core PRIVATE
  VideoWriter.h VideoWriter.cpp
  TextFile.h TextFile.cpp
  FrameSource.h FrameSource.cpp
  ZipArchive.h ZipArchive.cpp
  JsonFields.h
  Base64.h Base64.cpp)
# ZipArchive: the packs' shared zip reading and writing.
target_link_libraries(coart_core PRIVATE libzip::zip)
