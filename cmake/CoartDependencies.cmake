# Third-party packages, all from Debian (see `make deps`). Imported targets only, so their headers come in
# as system headers and project warnings stay about project code.

# Charts: the live preview's plots. No Multimedia: cameras and live streams come through OpenCV (V4L2, GStreamer), so
# the same core/io/LiveSource serves the CLI, the preview and the tests.  No SvgWidgets: nothing uses its widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg Charts Test)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)            # Eigen3::Eigen
find_package(dlib REQUIRED)                            # dlib::dlib
find_package(SQLite3 REQUIRED)                         # SQLite::SQLite3
find_package(ZLIB REQUIRED)                            # ZLIB::ZLIB (CRC-32)
find_package(PNG REQUIRED)                             # PNG::PNG (core/io/PngCodec: PNG without imgcodecs)
find_package(JPEG REQUIRED)                            # JPEG::JPEG (core/io/JpegCodec: JPEG without imgcodecs)
find_package(nlohmann_json 3 REQUIRED)                 # nlohmann_json::nlohmann_json
find_package(CLI11 REQUIRED)                           # CLI11::CLI11
# libzip (character packs), as libzip::zip. Not through its CMake package: on Debian 12 that also imports the
# zipcmp/zipmerge/ziptool executables, which live in other packages, and fails without them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)
add_library(libzip::zip ALIAS PkgConfig::LIBZIP)
# liblo (OSC live output, core/live), as liblo::lo. Debian 12's liblo-dev ships only a pkg-config file.
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET GLOBAL liblo>=0.29)
add_library(liblo::lo ALIAS PkgConfig::LIBLO)
# Layered art (core/art): expat parses OpenRaster's stack.xml (PSD is read by core/art itself). ImageMagick's
# Magick++ is only the independent PSD writer of tests/test_art and of the fuzz seeds, so a build of the programs
# alone (`make demo`: no tests) does not need it.
find_package(EXPAT REQUIRED)                           # EXPAT::EXPAT
if(COART_BUILD_TESTS OR COART_FUZZ)
  pkg_check_modules(MAGICKXX REQUIRED IMPORTED_TARGET GLOBAL Magick++)
  add_library(ImageMagick::Magick++ ALIAS PkgConfig::MAGICKXX)
endif()
if(COART_BUILD_BENCH)
  find_package(benchmark REQUIRED)                     # benchmark::benchmark
endif()

# OpenCV per module. Debian's OpenCVConfig.cmake only ships with the big libopencv-dev metapackage, and
# a bare ${OpenCV_LIBS} would drag in highgui (which links Qt5). So: imported targets named like OpenCV's.
set(COART_OPENCV_MODULES core imgproc imgcodecs videoio photo video)
find_package(OpenCV 4 QUIET COMPONENTS ${COART_OPENCV_MODULES})
if(NOT OpenCV_FOUND)
  find_path(COART_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  foreach(m ${COART_OPENCV_MODULES})
    find_library(COART_OPENCV_${m} opencv_${m} REQUIRED)
    add_library(opencv_${m} SHARED IMPORTED)
    set_target_properties(opencv_${m} PROPERTIES
      IMPORTED_LOCATION "${COART_OPENCV_${m}}"
      INTERFACE_INCLUDE_DIRECTORIES "${COART_OPENCV_INCLUDE}")
  endforeach()
endif()

# The voice (core/audio, core/lipsync): FFmpeg's demuxers, decoders and resampler read the audio of any clip;
# PocketSphinx (with sphinxbase) recognises phonemes with its US-English acoustic model (pocketsphinx-en-us).
# Debian 12 ships pkg-config files only.
pkg_check_modules(FFMPEG_AUDIO REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswresample libavutil)
add_library(FFmpeg::audio ALIAS PkgConfig::FFMPEG_AUDIO)
# Video files (core/media's video-file plugin): FFmpeg's demuxers, decoders and scaler, without OpenCV's videoio.
pkg_check_modules(FFMPEG_VIDEO REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)
add_library(FFmpeg::video ALIAS PkgConfig::FFMPEG_VIDEO)
pkg_check_modules(POCKETSPHINX REQUIRED IMPORTED_TARGET GLOBAL pocketsphinx sphinxbase)
# Debian 12's sphinxbase.pc names /usr/include/sphinxbase, which the package does not ship (its headers are under
# the multiarch folder); CMake refuses an imported target with a missing include folder.
get_target_property(COART_PS_INCLUDES PkgConfig::POCKETSPHINX INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER COART_PS_INCLUDES EXCLUDE REGEX "^/usr/include/sphinxbase$")
set_target_properties(PkgConfig::POCKETSPHINX PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${COART_PS_INCLUDES}")
add_library(PocketSphinx::pocketsphinx ALIAS PkgConfig::POCKETSPHINX)
# GStreamer with its app library (appsink): live sound for core/audio/LiveAudioSource.
pkg_check_modules(GSTREAMER_APP REQUIRED IMPORTED_TARGET GLOBAL gstreamer-1.0 gstreamer-app-1.0)
add_library(GStreamer::app ALIAS PkgConfig::GSTREAMER_APP)
# espeak-ng: the voice tests' synthetic speech with known phoneme timing (tests/support/EspeakSpeech).
if(COART_BUILD_TESTS)
  pkg_check_modules(ESPEAKNG REQUIRED IMPORTED_TARGET GLOBAL espeak-ng)
  add_library(espeak-ng::espeak-ng ALIAS PkgConfig::ESPEAKNG)
endif()
