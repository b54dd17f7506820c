# core/svg — SVG character art to pixels with QtSvg (Qt Gui, no widgets), for the CLI's character loading and the
# studio, so the command-line tool does not link the widget library. Not part of coart::core.
coart_core_module(svg DEPS io model render LIBS Qt6::Gui Qt6::Svg SOURCES
  SvgRasterizer.h SvgRasterizer.cpp)
