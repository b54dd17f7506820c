# core/io — files, video, zip and text I/O; the bottom of the order. Error.h and StepProgress.h (core/) belong
# here. OpenCV's core and imgproc, Eigen and nlohmann::json are public for every module above.
# ZipArchive: the packs' shared zip reading and writing (libzip, private). Video files are read through the
# video-file plugin (VideoFileBackend: FFmpeg alone); cameras, pipelines, writing video and images other than
# PNG/JPEG go through the media plugin (VideoBackend: videoio, imgcodecs); both are core/media's, loaded with
# dlopen on first use (MediaPlugin). PNG and JPEG are read here with libpng and libjpeg (PngCodec, JpegCodec, ImageFile).
coart_core_module(io
  LIBS opencv_core opencv_imgproc Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_LIBS libzip::zip PNG::PNG JPEG::JPEG ZLIB::ZLIB ${CMAKE_DL_LIBS}
  SOURCES
  ../Error.h
  ../StepProgress.h
  VideoWriter.h VideoWriter.cpp
  TextFile.h TextFile.cpp
  Csv.h Csv.cpp
  FrameSource.h FrameSource.cpp
  LiveSource.h LiveSource.cpp
  SizeText.h SizeText.cpp
  VideoProbe.h VideoProbe.cpp
  ZipArchive.h ZipArchive.cpp
  JsonFields.h
  PngHeader.h
  NamedBlobs.h
  Base64.h Base64.cpp
  PrintableText.h PrintableText.cpp
  DataPaths.h DataPaths.cpp
  MediaPlugin.h MediaPlugin.cpp
  VideoBackend.h VideoBackend.cpp
  VideoFileBackend.h VideoFileBackend.cpp
  VideoSignature.h
  FrameHeap.h FrameHeap.cpp
  PngCodec.h PngCodec.cpp
  JpegCodec.h JpegCodec.cpp
  ImageFile.h ImageFile.cpp
  EnumNames.h)
# core/Version.h, generated from the project's version.
configure_file("${PROJECT_SOURCE_DIR}/core/Version.h.in" "${PROJECT_BINARY_DIR}/generated/core/Version.h" @ONLY)
target_include_directories(coart_io PUBLIC "${PROJECT_BINARY_DIR}/generated")
# Where dlib's landmark model is when the prefix has none of its own (core/io/DataPaths.h): Debian's libdlib-data.
set(COART_DLIB_MODEL_PATH "/usr/share/dlib/shape_predictor_68_face_landmarks.dat" CACHE FILEPATH
    "dlib's 68-point shape predictor, used when PREFIX/share/dlib has none")
set_property(SOURCE DataPaths.cpp APPEND PROPERTY COMPILE_DEFINITIONS "COART_DLIB_MODEL_PATH=\"${COART_DLIB_MODEL_PATH}\"")
# Whatever links core/io can open the media plugin: it is built first, in the folder MediaPlugin looks in.
add_dependencies(coart_io coart_media coart_video_file)
set_property(SOURCE MediaPlugin.cpp APPEND PROPERTY COMPILE_DEFINITIONS "COART_PLUGIN_DIR=\"${COART_PLUGIN_DIR}\"")
