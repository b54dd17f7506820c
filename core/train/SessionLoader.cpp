#include "core/train/SessionLoader.h"

#include "core/Error.h"
#include "core/face/MouthOpening.h"
#include "core/face/NeutralReference.h"
#include "core/io/FrameSource.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coart {

bool refineByDefault(const std::string& aligner) { return aligner == "landmarks"; }

namespace {

bool refines(const SessionLoadOptions& o) { return o.refine.value_or(refineByDefault(o.aligner)); }

/// One clip of the manifest, aligned and normalised (its canonical frames kept when `keepCanonical`).
TrainingClip loadClip(const SessionManifest& manifest, const SessionClip& sc, const FaceTemplate& t, FaceAligner& aligner,
                      const SessionLoadOptions& o, bool keepCanonical, ClipLoadReport& rep)
{
    const std::string who = "clip \"" + sc.name + "\"";
    TrainingClip clip;
    clip.name = sc.name;
    clip.gesture = sc.gesture;
    for (const auto& m : sc.muscles) {
        const int i = t.muscleIndex(m);
        if (i < 0)
            throw Error(who + ": the template has no muscle \"" + m + "\"");
        clip.muscles.push_back(i);
    }
    std::unique_ptr<FrameSource> source;
    try {
        source = openFrameSource(manifest.clipPath(sc).string());
    } catch (const Error& e) {
        throw Error(who + ": " + e.what());
    }
    aligner.reset();
    rep = {sc.name, 0, 0};
    cv::Mat frame;
    for (int f = 0; source->read(frame); ++f) {
        if (sc.range && (f < sc.range->first || f > sc.range->last))
            continue;
        const AlignedFace face = aligner.align(frame);
        ++rep.frames;
        rep.found += !face.lost;
        clip.found.push_back(!face.lost);
        clip.frames.push_back(face.lost ? cv::Mat(cv::Mat1f::zeros(t.canonicalSize)) : face.normalised);
        if (keepCanonical)
            clip.canonical.push_back(face.lost ? cv::Mat() : face.canonical);
        clip.mouthOpening.push_back(face.lost ? std::numeric_limits<double>::quiet_NaN() : innerLipOpening(face.points));
    }
    if (std::none_of(clip.mouthOpening.begin(), clip.mouthOpening.end(), [](double o) { return std::isfinite(o); }))
        clip.mouthOpening.clear(); // an aligner without landmarks (the markers)
    if (clip.frames.empty())
        throw Error(who + ": " + manifest.clipPath(sc).string() + " has no frames");
    if (rep.found == 0)
        throw Error(who + ": no face was found in any of its " + std::to_string(rep.frames) + " frames (aligner " +
                    o.aligner + ")");
    if (o.useManifestBounded && sc.bounded) {
        // Manifest ranges count frames of the file; the clip starts at the range's first frame.
        const int offset = sc.range ? sc.range->first : 0;
        clip.range = FrameRange{sc.bounded->first - offset, sc.bounded->last - offset};
    }
    return clip;
}

} // namespace

NormalisationSettings normalisationOf(const SessionLoadOptions& options)
{
    NormalisationSettings n;
    n.aligner = options.aligner;
    n.lighting = lightingName(options.alignment.lighting);
    n.markerTransform = options.alignment.markerTransform;
    n.smoothTransform = options.alignment.smooth.value_or(!refines(options) && smoothsByDefault(options.aligner));
    n.canonicalSize = options.alignment.canonicalSize;
    return n;
}

std::vector<TrainingClip> loadSession(const SessionManifest& manifest, const FaceTemplate& t,
                                      const SessionLoadOptions& o, std::vector<ClipLoadReport>* report,
                                      const TrainingProgress& progress, cv::Mat* reference)
{
    if (manifest.clips.empty())
        throw Error("session of \"" + manifest.actor + "\": the manifest has no clips");
    AlignerOptions ao = o.alignment;
    ao.canonicalSize = t.canonicalSize;
    ao.smooth = normalisationOf(o).smoothTransform;
    ao.reference = cv::Mat();
    if (refines(o)) {
        // Analysis must register onto the same face, so a caller that would drop it is a bug to stop here.
        if (!reference)
            throw Error("session of \"" + manifest.actor + "\": registering onto the neutral face needs somewhere "
                        "to keep that face for the model (loadSession's reference)");
        // The reference: the neutral clip's mean canonical face, aligned by the aligner alone.
        const auto neutral = std::find_if(manifest.clips.begin(), manifest.clips.end(),
                                          [](const SessionClip& c) { return c.muscles.empty(); });
        if (neutral == manifest.clips.end())
            throw Error("session of \"" + manifest.actor + "\": no neutral clip to register the frames onto");
        if (progress && !progress(0, "aligning " + neutral->name + " for the neutral reference"))
            throw Error("training cancelled");
        const std::unique_ptr<FaceAligner> plain = createAligner(o.aligner, ao);
        ClipLoadReport ignored;
        ao.reference = meanCanonical(loadClip(manifest, *neutral, t, *plain, o, true, ignored).canonical);
        *reference = ao.reference.clone();
    }
    std::unique_ptr<FaceAligner> aligner = createAligner(o.aligner, ao);
    std::vector<TrainingClip> clips;
    for (std::size_t c = 0; c < manifest.clips.size(); ++c) {
        const SessionClip& sc = manifest.clips[c];
        if (progress && !progress(double(c) / manifest.clips.size(), "aligning " + sc.name))
            throw Error("training cancelled");
        ClipLoadReport rep;
        TrainingClip clip = loadClip(manifest, sc, t, *aligner, o, o.keepCanonical, rep);
        if (o.keepCanonical)
            for (cv::Mat& m : clip.canonical)
                if (m.empty())
                    m = cv::Mat1b::zeros(t.canonicalSize);
        if (report)
            report->push_back(rep);
        clips.push_back(std::move(clip));
    }
    return clips;
}

} // namespace coart
