# core/art — layered art from the artist's own tools: OpenRaster (.ora: zip + stack.xml + PNG layers, through
# core/io's hostile-safe zip reader and expat) and PSD/PSB (the studio's own reader: PsdReader, PsdCursor,
# PsdChannelDecoder with zlib for ZIP channels, PsdColour), mapped to a character's neutral face and state
# samples by layer names (docs/layered-art.md).
coart_core_module(art DEPS io model render
  PRIVATE_LIBS EXPAT::EXPAT ZLIB::ZLIB
  SOURCES
  LayeredImage.h LayeredImage.cpp
  OpenRasterReader.h OpenRasterReader.cpp
  PsdCursor.h
  PsdChannelDecoder.h PsdChannelDecoder.cpp
  PsdColour.h PsdColour.cpp
  PsdReader.h PsdReader.cpp
  LayerMapping.h LayerMapping.cpp)
