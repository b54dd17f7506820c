#pragma once
// Test data for the project database tests and benchmarks (app/bench): a trained actor model (every region of
// the default template trained on a ToyRegion, so it is a real model that validateRegionModel accepts), a
// character with art for every state, and a real video file written with OpenCV's FFmpeg backend (in the media plugin).
#include "core/Error.h"
#include "core/io/VideoBackend.h"
#include "core/model/ActorModel.h"
#include "core/render/Character.h"
#include "core/synth/ToyRegion.h"
#include "core/train/SignatureBasis.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <random>
#include <string>

namespace coart::testing {

/// Trains every region of template `t` on a `side` x `side` toy region (PCA: fast and deterministic).
inline ActorModel toyActorModel(const FaceTemplate& t, const std::string& actor, int side, std::uint64_t seed)
{
    ActorModel m;
    m.actor = actor;
    m.faceTemplate = t;
    m.basis = BasisKind::Pca;
    m.trainingParameters = {{"basis", "pca"}, {"seed", seed}};
    m.report = {{"note", "toy"}};
    std::mt19937_64 rng(seed);
    for (const Region& r : m.faceTemplate.regions) {
        const ToyRegion toy({side, side}, static_cast<int>(r.muscles.size()), seed + r.muscles.front());
        RegionTrainingSet set;
        set.region = r.name;
        set.neutral.resize(toy.dimension(), 8);
        const std::vector<double> relaxed(r.muscles.size(), 0.0);
        for (int t = 0; t < 8; ++t)
            set.neutral.col(t) = toy.sample(relaxed, 0.01, rng);
        for (std::size_t i = 0; i < r.muscles.size(); ++i)
            set.entries.push_back({m.faceTemplate.muscles[static_cast<std::size_t>(r.muscles[i])].name,
                                   {r.muscles[i]}, toy.gesture(static_cast<int>(i), 6, 0.01, rng), {}});
        BasisOptions o;
        o.kind = BasisKind::Pca;
        m.regions.push_back(trainRegion(set, o));
    }
    return m;
}

/// Trains every region of the default template on a `side` x `side` toy region.
inline ActorModel toyActorModel(const std::string& actor, int side = 16, std::uint64_t seed = 1)
{
    return toyActorModel(defaultTemplate(), actor, side, seed);
}

/// A character over the default template: a 160x200 neutral face, one element per region, 2 states per muscle.
inline Character toyCharacter(const std::string& name, std::uint64_t seed = 1)
{
    cv::RNG rng(seed);
    Character c;
    c.name = name;
    c.neutral = cv::Mat(200, 160, CV_8UC4);
    rng.fill(c.neutral, cv::RNG::UNIFORM, 0, 256);
    const FaceTemplate t = defaultTemplate();
    for (std::size_t r = 0; r < t.regions.size(); ++r) {
        CharacterRegion cr;
        cr.name = t.regions[r].name;
        cr.placement = {static_cast<int>(r % 3) * 50 + 5, static_cast<int>(r / 3) * 60 + 10, 40, 30};
        cr.mask = cv::Mat1b(cr.placement.size(), 0);
        cv::ellipse(cr.mask, {20, 15}, {18, 13}, 0, 0, 360, 255, cv::FILLED);
        cr.muscles = t.regions[r].muscles;
        cr.states.assign(cr.muscles.size(), 2);
        for (int m : cr.muscles)
            for (int s = 1; s <= 2; ++s) {
                StateSample sample;
                sample.muscle = m;
                sample.state = s;
                sample.image = cv::Mat(cr.placement.size(), CV_8UC4);
                rng.fill(sample.image, cv::RNG::UNIFORM, 0, 256);
                sample.provenance.kind = SampleProvenance::Kind::File;
                sample.provenance.file = cr.name + "-" + std::to_string(m) + "-" + std::to_string(s) + ".png";
                cr.samples.push_back(sample);
            }
        c.regions.push_back(cr);
    }
    return c;
}

/// A flat-coloured character over template `t` on an opaque `canvas`: every region placed where the template has
/// it, three states per muscle, each state its own colour, so a change of state or level changes pixels (the
/// benchmarks' and the live pipeline tests' character).
inline Character flatCharacter(const FaceTemplate& t, cv::Size canvas, const std::string& name = "flat")
{
    Character c;
    c.name = name;
    c.neutral = cv::Mat(canvas, CV_8UC4, cv::Scalar(180, 200, 220, 255));
    for (const Region& tr : t.regions) {
        CharacterRegion r = placeTemplateRegion(tr, canvas);
        for (int m : tr.muscles) {
            r.states.push_back(3);
            for (int k = 1; k <= 3; ++k)
                r.samples.push_back({m, k, cv::Mat(r.placement.size(), CV_8UC4, cv::Scalar(60.0 * k, 10.0 * m, 120, 255)), {}});
        }
        c.regions.push_back(std::move(r));
    }
    return c;
}

/// Writes a real FFV1 video (the codec the project uses for lossless clips) of `frames` moving-bar frames.
inline void writeToyVideo(const std::filesystem::path& file, int frames, cv::Size size = {64, 48}, double fps = 30)
{
    const std::unique_ptr<media::Writer> w = media::videoBackend().writer();
    if (!w->open(file.string(), cv::CAP_FFMPEG, media::fourcc('F', 'F', 'V', '1'), fps, size, true) || !w->isOpened())
        throw Error(file.string() + ": cannot write a test video");
    for (int f = 0; f < frames; ++f) {
        cv::Mat3b img(size, cv::Vec3b(40, 40, 40));
        cv::rectangle(img, cv::Rect(f % size.width, 0, 6, size.height), cv::Scalar(200, 180, 20), cv::FILLED);
        w->write(img);
    }
}

} // namespace coart::testing
