#pragma once
// NaturalMotion — what a person in front of a camera does besides what they were asked for (issue 28): blinks
// (full and half), glances, breathing and a few words. The natural training session lays it over every clip, so
// a clip of one gesture carries other regions' incidental motion, as real footage does; the performance shares
// the shapes of its blinks and syllables. Seeded and deterministic, with the truth in the frames' levels, gaze
// and pose.
#include "core/synth/FaceRenderer.h"

#include <random>
#include <utility>
#include <vector>

namespace coart {

/// One blink: the lids close in `close` s, stay shut up to `shut` s and reopen in `open` s, to `depth` of full
/// closure (1 a full blink, 0.4–0.7 a half one). `side` -1 both lids, or the one lid's muscle (6 or 7: a wink).
struct Blink {
    double start = 0;
    int side = -1;
    double close = 0.12, shut = 0, open = 0.2, depth = 1;
    /// The lids' closure at `t` seconds, in [0, depth].
    double closure(double t) const;
};

/// Draws a blink's shape from `rng` as people blink (Kwon et al., "High-speed camera characterization of voluntary
/// eye blinking kinematics", J R Soc Interface 2013: the lid closes in ≈100 ms and reopens more slowly): closing in
/// 100–150 ms, shut up to one frame, reopening in 150–250 ms, one blink in five a half blink (40–70 % closure).
/// Four draws, in that order (close, shut, open, half?) plus one for a half blink's depth.
void drawBlinkShape(std::mt19937_64& rng, double fps, Blink& blink);

/// Speech: utterances with syllables at 4–6 Hz, the jaw (jaw-drop) opening on each one (a raised-cosine bump) and
/// the lips (lips-apart-left/-right) a little apart through an utterance and following the jaw, each side a few
/// percent off the other.
struct SpeechTrack {
    struct Syllable {
        double start, length, peak;
    };
    std::vector<Syllable> syllables;
    std::vector<std::pair<double, double>> utterances; ///< [start, end) seconds
    double lipsLeft = 1, lipsRight = 1;
    /// Raises `levels`' lips-apart-left/-right and jaw-drop (16, 17, 18) to the speech at `t` seconds.
    void apply(double t, MuscleLevels& levels) const;
};

/// Utterances from `rng` over [0, duration): the first starting in `firstStart`, each lasting `length` seconds
/// (cut at `duration`), the next starting `gap` seconds after the previous one's last syllable. The draws: the two
/// lips' factors, then per utterance its length and syllables (rate, peak each), then the gap.
SpeechTrack planSpeech(std::mt19937_64& rng, double duration, std::pair<double, double> firstStart,
                       std::pair<double, double> length, std::pair<double, double> gap);

/// What the actor does incidentally during one clip.
struct NaturalOptions {
    bool eyes = true;    ///< the eyes blink and glance (off for a clip that trains the eyes themselves)
    bool talk = false;   ///< a few words somewhere in the clip (off for a clip that trains the mouth or chin)
};

/// The incidental motion of one clip of `seconds`, drawn from `seed`.
class NaturalMotion {
public:
    NaturalMotion(std::uint64_t seed, double seconds, double fps, const NaturalOptions& options);

    /// Adds the motion at `t` seconds to a frame: eyelids and lips raised to the blinks and the speech (max with
    /// what the gesture does), the gaze set, breathing added to the pose.
    void apply(double t, SynthFrame& frame) const;

    const std::vector<Blink>& blinks() const { return blinks_; }
    const SpeechTrack& speech() const { return speech_; }

private:
    struct Glance {
        double start, saccade, hold;
        cv::Point2d target; ///< canonical pixels, + right / down
    };
    std::vector<Blink> blinks_;
    std::vector<Glance> glances_;
    SpeechTrack speech_;
    double breathPeriod_ = 4, breathPhase_ = 0, breathRise_ = 0.6, breathScale_ = 0.003;
};

} // namespace coart
