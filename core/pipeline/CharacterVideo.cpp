#include "core/pipeline/CharacterVideo.h"

#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/audio/AudioMuxer.h"
#include "core/io/FrameSource.h"
#include "core/render/Compositor.h"
#include "core/render/FrameWriter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <system_error>

namespace coart {

namespace fs = std::filesystem;

namespace {

bool isMp4(const fs::path& out) { return out.extension() == ".mp4" || out.extension() == ".MP4"; }

/// The output while it is being written: a hidden file beside the MP4, or a hidden folder inside the PNG folder.
/// commit() moves the frames into place; without it the destructor removes the staging and any folder it created,
/// so a cancel or failure leaves the output as it was.
class StagedOutput {
public:
    explicit StagedOutput(const fs::path& out) : out_(out)
    {
        std::error_code ec;
        if (isMp4(out)) {
            const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
            if (!fs::is_directory(folder, ec))
                throw Error(out.string() + ": cannot write the video, folder " + folder.string() + " does not exist");
            if (fs::is_directory(out, ec))
                throw Error(out.string() + ": is a folder, not a video file");
            // Keeps the .mp4 extension: FFmpeg picks the container from it.
            staging_ = folder / ("." + out.filename().string() + ".partial.mp4");
            // A probe now, so an unwritable folder is reported before a long analysis rather than after it.
            const bool writable = std::ofstream(staging_).good();
            fs::remove(staging_, ec);
            if (!writable)
                throw Error(out.string() + ": cannot write the video (no permission to write in " + folder.string() +
                            ")");
            return;
        }
        if (!out.extension().empty() && !fs::is_directory(out, ec))
            throw Error(out.string() + ": a character video is written as .mp4 or as PNG frames into a folder, not as \"" +
                        out.extension().string() + "\"");
        if (fs::exists(out, ec) && !fs::is_directory(out, ec))
            throw Error(out.string() + ": exists and is not a folder (PNG frames go into a folder)");
        // The outermost folder that does not exist yet is created here and removed again on failure.
        for (fs::path p = fs::absolute(out, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
            created_ = p;
            if (p == p.parent_path())
                break;
        }
        fs::create_directories(out, ec);
        staging_ = out / ".coart-partial";
        fs::remove_all(staging_, ec); // left by a run that was killed
        if (!fs::is_directory(out, ec) || !fs::create_directory(staging_, ec)) {
            removeStaging();
            throw Error(out.string() + ": cannot create or write into the folder for PNG frames");
        }
    }

    ~StagedOutput()
    {
        if (!committed_)
            removeStaging();
    }

    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    /// Where the frames are written meanwhile.
    const fs::path& staging() const { return staging_; }
    const fs::path& out() const { return out_; }

    void commit()
    {
        std::error_code ec;
        if (isMp4(out_)) {
            fs::rename(staging_, out_, ec);
        } else {
            for (const auto& f : fs::directory_iterator(staging_, ec)) {
                fs::rename(f.path(), out_ / f.path().filename(), ec);
                if (ec)
                    break;
            }
            if (!ec)
                fs::remove(staging_, ec);
        }
        if (ec)
            throw Error(out_.string() + ": cannot move the rendered frames into place: " + ec.message());
        committed_ = true;
    }

private:
    void removeStaging()
    {
        std::error_code ec;
        fs::remove_all(staging_, ec);
        if (!created_.empty())
            fs::remove_all(created_, ec);
    }

    fs::path out_;
    fs::path staging_;
    fs::path created_; ///< empty when the PNG folder existed
    bool committed_ = false;
};

/// Renders into `staged`; progress reports `before + i` of `total` (0: unknown) after frame i of the curves.
CharacterVideoResult renderStaged(StagedOutput& staged, const Character& character, const MuscleCurves& curves,
                                  const CharacterVideoOptions& options, const std::vector<cv::Mat>* inputs,
                                  const StepProgress& progress, long long before, long long total)
{
    const fs::path& out = staged.out();
    if (curves.levels.empty())
        throw Error(out.string() + ": no frames to render (the curves are empty)");
    if (options.sideBySide && (!inputs || inputs->size() != curves.levels.size()))
        throw Error(out.string() + ": side by side needs one input frame per row of the curves (" +
                    std::to_string(curves.levels.size()) + " rows, " + std::to_string(inputs ? inputs->size() : 0) +
                    " input frames)");
    RenderOptions o = options.render;
    if (o.size.empty())
        o.size = {character.canvas().width & ~1, character.canvas().height & ~1};
    const cv::Mat* first = options.sideBySide ? &inputs->front() : nullptr;
    const int inputWidth = first ? (first->cols * o.size.height / first->rows) & ~1 : 0;
    CharacterVideoResult r;
    r.size = o.size;
    // The sound is decoded before any frame is drawn: a bad audio file fails at once. 48 kHz for listening.
    std::optional<AudioClip> sound;
    if (!options.audio.empty()) {
        if (out.extension() != ".mp4")
            throw Error(out.string() + ": sound (" + options.audio.string() + ") needs an .mp4 output, not PNG frames");
        sound = decodeAudio(options.audio, {48000});
    } else if (options.sound) {
        if (out.extension() != ".mp4")
            throw Error(out.string() + ": sound (" + options.sound->source + ") needs an .mp4 output, not PNG frames");
        sound = options.sound;
    }
    const std::string what = "rendering character \"" + character.name + "\" to " + out.string();
    try {
        auto writer = std::make_unique<FrameWriter>(staged.staging(), curves.framesPerSecond(),
                                                    cv::Size(o.size.width + inputWidth, o.size.height));
        renderCurves(character, curves, o, [&](int i, const cv::Mat& frame) {
            if (!first) {
                writer->write(frame);
            } else {
                cv::Mat left, row;
                cv::resize((*inputs)[static_cast<std::size_t>(i)], left, {inputWidth, o.size.height});
                if (left.channels() == 1)
                    cv::cvtColor(left, left, cv::COLOR_GRAY2BGR);
                cv::hconcat(left, flatten(frame, cv::Scalar(255, 255, 255)), row);
                writer->write(row);
            }
            reportStep(progress, before + i + 1, total, what);
        });
        r.frames = writer->written();
        r.video = writer->isVideo();
        r.codec = r.video ? writer->fourcc() : std::string("PNG");
        writer.reset(); // finishes the MP4 before it moves
        if (sound) {
            // Muxed into a second hidden file, which then replaces the silent one.
            const fs::path silent = staged.staging(), withSound = fs::path(silent).concat(".sound.mp4");
            try {
                muxAudioIntoVideo(silent, *sound, withSound);
            } catch (...) {
                std::error_code ec;
                fs::remove(withSound, ec);
                throw;
            }
            std::error_code ec;
            fs::rename(withSound, silent, ec);
            if (ec)
                throw Error(out.string() + ": cannot move the video with sound into place (" + ec.message() + ")");
            r.audio = true;
        }
    } catch (const StepCancelled&) {
        throw;
    } catch (const Error& e) {
        // Name the user's output, not the hidden staging path.
        std::string message = e.what();
        const std::string staging = staged.staging().string();
        for (auto at = message.find(staging); at != std::string::npos; at = message.find(staging, at))
            message.replace(at, staging.size(), out.string());
        throw Error(message);
    }
    staged.commit();
    return r;
}

} // namespace

CharacterVideoResult renderCharacterVideo(const Character& character, const MuscleCurves& curves, const fs::path& out,
                                          const CharacterVideoOptions& options, const StepProgress& progress,
                                          const std::vector<cv::Mat>* inputs)
{
    StagedOutput staged(out);
    const auto rows = static_cast<long long>(curves.levels.size());
    reportStep(progress, 0, rows, out.string());
    return renderStaged(staged, character, curves, options, inputs, progress, 0, rows);
}

CharacterVideoResult analyzeAndRenderCharacterVideo(const Character& character, const ActorModel& model,
                                                    const std::string& input, const fs::path& out,
                                                    const CharacterVideoOptions& options, const StepProgress& progress)
{
    StagedOutput staged(out); // before any frame is analysed
    auto source = openFrameSource(input);
    const long long count = std::max(0, source->frameCount());
    reportStep(progress, 0, 2 * count, source->description());
    MuscleCurves curves;
    std::vector<cv::Mat> inputs;
    bool cancelled = false;
    long long done = 0;
    for (const CurveFrame& f : analyzeSource(*source, model, options.analysis, [&](const cv::Mat& in, const CurveFrame&) {
             if (options.sideBySide)
                 inputs.push_back(in.clone());
             ++done;
             // A container may under-count; the total then grows with the frames seen.
             cancelled = progress && !progress(done, count > 0 ? 2 * std::max(count, done) : 0);
             return !cancelled;
         })) {
        curves.frames.push_back(f.frame);
        curves.times.push_back(f.time);
        curves.levels.push_back(f.analysis.levels);
    }
    if (cancelled)
        throw StepCancelled(source->description());
    const auto rows = static_cast<long long>(curves.levels.size());
    return renderStaged(staged, character, curves, options, &inputs, progress, rows, 2 * rows);
}

} // namespace coart
