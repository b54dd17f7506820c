#pragma once
// PsdCursor — big-endian reading of a PSD/PSB file held in memory, every read checked against the end of the
// section it is in, so a lying length anywhere gives "truncated PSD (the layer record runs past the end of the
// layer info at byte N)" instead of a read past the buffer. A section is a sub-cursor over the bytes its length
// declares (checked against the enclosing one first). Internal to core/art's PSD reader (PsdReader.cpp).
#include "core/Error.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace coart::psd {

class PsdCursor {
public:
    /// The whole file: `data` of `size` bytes, `file` for messages.
    PsdCursor(const std::uint8_t* data, std::size_t size, std::string file)
        : data_(data), end_(size), at_(0), file_(std::move(file)), section_("file")
    {
    }

    std::uint64_t read(int bytes, const char* what)
    {
        need(static_cast<std::uint64_t>(bytes), what);
        std::uint64_t v = 0;
        for (int i = 0; i < bytes; ++i)
            v = (v << 8) | data_[at_++];
        return v;
    }
    std::uint8_t u8(const char* what) { return static_cast<std::uint8_t>(read(1, what)); }
    std::uint16_t u16(const char* what) { return static_cast<std::uint16_t>(read(2, what)); }
    std::uint32_t u32(const char* what) { return static_cast<std::uint32_t>(read(4, what)); }
    std::int16_t i16(const char* what) { return static_cast<std::int16_t>(read(2, what)); }
    std::int32_t i32(const char* what) { return static_cast<std::int32_t>(read(4, what)); }
    /// A PSD length field: 4 bytes, or 8 in a PSB where the format widens it (`wide`).
    std::uint64_t length(bool wide, const char* what) { return read(wide ? 8 : 4, what); }
    /// Four bytes as text ("8BIM", "lsct").
    std::string tag(const char* what)
    {
        need(4, what);
        std::string s(reinterpret_cast<const char*>(data_ + at_), 4);
        at_ += 4;
        return s;
    }

    void skip(std::uint64_t bytes, const char* what)
    {
        need(bytes, what);
        at_ += static_cast<std::size_t>(bytes);
    }
    /// The next `bytes` bytes as a section of their own named `what`; this cursor moves past them.
    PsdCursor section(std::uint64_t bytes, const char* what)
    {
        need(bytes, what);
        PsdCursor s(*this);
        s.end_ = at_ + static_cast<std::size_t>(bytes);
        s.section_ = what;
        at_ = s.end_;
        return s;
    }
    /// Where the next byte is, for the bytes of a compressed channel.
    const std::uint8_t* here() const { return data_ + at_; }
    std::size_t remaining() const { return end_ - at_; }
    std::size_t position() const { return at_; }
    bool atEnd() const { return at_ == end_; }
    /// The next byte without consuming it (0 at the end).
    std::uint8_t peek() const { return at_ < end_ ? data_[at_] : 0; }
    const std::string& file() const { return file_; }

    /// Throws the cursor's "FILE: truncated PSD (…)" when fewer than `bytes` remain in the section.
    void need(std::uint64_t bytes, const char* what) const
    {
        if (bytes > end_ - at_)
            throw Error(file_ + ": truncated PSD (the " + what + " runs past the end of the " + section_ +
                        " at byte " + std::to_string(end_) + ")");
    }

private:
    const std::uint8_t* data_;
    std::size_t end_, at_;
    std::string file_;
    std::string section_;
};

} // namespace coart::psd
