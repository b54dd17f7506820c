target_sources(coart_core PRIVATE
  Character.h)
