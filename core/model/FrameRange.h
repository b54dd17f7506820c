#pragma once
// FrameRange — an inclusive range of frame indices of a clip: a clip's usable frames, or a bounded gesture
// (paper §5: first non-neutral frame → first frame of maximum actuation).
namespace coart {

struct FrameRange {
    int first = 0;
    int last = 0;
    bool valid() const { return first >= 0 && last >= first; }
    int length() const { return valid() ? last - first + 1 : 0; }
    bool operator==(const FrameRange&) const = default;
};

} // namespace coart
