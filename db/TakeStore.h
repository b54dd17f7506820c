#pragma once
// TakeStore — recorded performances: per-frame muscle vectors (16 levels in [0,1] for the default template) with
// timestamps, as analysis produces them, optionally tied to the model that analysed them and the character they
// drove. A take can be saved whole or recorded live by appending frames (each append one transaction). Frames
// recorded from analysis also keep whether the face was found and each region's state, so a take exports the very
// curves file `coart analyze --out` writes (takeCurves).
#include "core/analyze/Curves.h"
#include "core/render/CurvesCsv.h"

#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct TakeFrame {
    double time = 0;            ///< seconds from the start of the take
    std::vector<double> levels; ///< one level per template muscle
    bool found = true;          ///< the face was found (false: analysis held its last pose)
    std::vector<RegionState> regions = {}; ///< per template region, when recorded from analysis; empty otherwise
};

struct Take {
    std::string name;
    long long model = 0;     ///< the model that produced it (0: none)
    long long character = 0; ///< the character it drove (0: none)
    int muscles = 16;
    double fps = 30;
    std::vector<TakeFrame> frames;
};

struct TakeInfo {
    long long id = 0;
    std::string name;
    long long model = 0, character = 0;
    int muscles = 0;
    double fps = 0;
    long long frames = 0;
    double duration = 0; ///< time of the last frame
    std::string createdAt;
};

/// One analysed frame as a take frame (its levels, found flag and region states).
TakeFrame takeFrame(const CurveFrame& frame);
/// A take's frames as curves (frame numbers 0, 1, … in order), for the curves writers and the renderer.
std::vector<CurveFrame> takeCurves(const Take& take);
/// A take's levels as the renderer reads curves (`coart take render`, the studio's take player); throws
/// coart::Error naming the take when it has no frames.
MuscleCurves takeMuscleCurves(const Take& take);

class TakeStore {
public:
    explicit TakeStore(Connection& c) : c_(c) {}

    /// Saves a whole take; one of that name is replaced atomically (same id), keeping its sound and mouth cues
    /// (db/TakeAudio.h: they are replaced or removed there). Returns its id.
    long long save(const Take& take);
    /// Appends frames to a take (numbered after its last frame); their times must not go backwards.
    void append(long long take, const std::vector<TakeFrame>& frames);
    Take load(long long id) const;
    std::vector<TakeInfo> list() const;
    std::optional<TakeInfo> find(const std::string& name) const;
    TakeInfo get(long long id) const;
    void remove(long long id);

private:
    Connection& c_;
};

} // namespace coart::db
