<?xml version="1.0" encoding="UTF-8"?>
<!-- The MIME type of a CoArt Studio project. A .coart file is an SQLite database whose header says so: the
     16-byte "SQLite format 3\0" at offset 0, then PRAGMA application_id (db/Schema.h: kApplicationId, "CoAr") as
     a big-endian 32-bit integer at offset 68. Matching both recognises a project by content, whatever its name;
     the priority beats the generic SQLite type's magic (50) and its glob. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-coart-project">
    <comment>CoArt Studio project</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <icon name="org.coartstudio.CoArtStudio"/>
    <glob pattern="*.coart"/>
    <magic priority="80">
      <match type="string" value="SQLite format 3\000" offset="0">
        <match type="big32" value="0x436F4172" offset="68"/>
      </match>
    </magic>
  </mime-type>
</mime-info>
