# core/art — layered art from the artist's own tools: OpenRaster (.ora: zip + stack.xml + PNG layers, through
# core/io's hostile-safe zip reader and expat) and PSD (ImageMagick's Magick++, only in PsdReader.cpp), mapped to
# a character's neutral face and state samples by layer names (docs/layered-art.md).
coart_core_module(art DEPS io model render
  PRIVATE_LIBS EXPAT::EXPAT ImageMagick::Magick++
  SOURCES
  LayeredImage.h LayeredImage.cpp
  OpenRasterReader.h OpenRasterReader.cpp
  PsdReader.h PsdReader.cpp
  LayerMapping.h LayerMapping.cpp)
