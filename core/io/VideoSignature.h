#pragma once
// VideoSignature — whether a file's first bytes are those of a video container: MP4 / QuickTime (an "ftyp",
// "moov", "mdat", "free", "skip" or "wide" box first), Matroska / WebM (EBML's magic), AVI ("RIFF" … "AVI "),
// Ogg and FLV. None of OpenCV's image formats starts so, so a file that does is no image and core/io/ImageFile need
// not load the media plugin to ask imgcodecs (core/io/FrameSource: a video's first frame without it).
#include <cstddef>
#include <cstring>

namespace coart {

/// `head`: the file's first `size` bytes (12 are enough).
inline bool isVideoContainer(const unsigned char* head, std::size_t size)
{
    const auto at = [&](std::size_t offset, const char* magic) {
        const std::size_t n = std::strlen(magic);
        return size >= offset + n && std::memcmp(head + offset, magic, n) == 0;
    };
    for (const char* box : {"ftyp", "moov", "mdat", "free", "skip", "wide"})
        if (at(4, box))
            return true;
    return at(0, "\x1A\x45\xDF\xA3") || (at(0, "RIFF") && at(8, "AVI ")) || at(0, "OggS") || at(0, "FLV\x01");
}

} // namespace coart
