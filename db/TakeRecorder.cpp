#include "db/TakeRecorder.h"

#include "core/Error.h"
#include "db/Sqlite.h"
#include "db/TakeAudio.h"

namespace coart::db {

TakeRecorder::TakeRecorder(Project& project, const std::string& name, int muscles, double fps, long long model,
                           long long character)
    : project_(project), take_{name, model, character, muscles, fps, {}}, name_(name)
{
    checkName(project, name);
}

void TakeRecorder::checkName(const Project& project, const std::string& name)
{
    if (name.empty())
        throw Error(project.path().string() + ": a take needs a name");
    if (project.takes().find(name))
        throw Error(project.path().string() + ": a take \"" + name + "\" exists already (coart take remove it, or "
                    "choose another name)");
}

void TakeRecorder::queue(const CurveFrame& frame) { queue_.push_back(takeFrame(frame)); }

void TakeRecorder::queueAudio(const coart::AudioClip& chunk)
{
    if (!chunk.samples.empty())
        audioQueue_.push_back(chunk);
}

void TakeRecorder::queueCues(const std::vector<coart::MouthCue>& cues) { cuesQueue_ = cues; }

bool TakeRecorder::flush(Wait wait)
{
    const Connection::Lock lock = wait == Wait::Yes ? project_.connection().lock() : project_.connection().tryLock();
    if (!lock.owns_lock())
        return false;
    write();
    return true;
}

void TakeRecorder::append(const CurveFrame& frame)
{
    queue(frame);
    flush(Wait::Yes);
}

void TakeRecorder::write()
{
    if (!id_)
        id_ = project_.takes().save(take_);
    if (queue_.empty() && audioQueue_.empty() && !cuesQueue_)
        return;
    std::vector<TakeFrame> batch;
    batch.swap(queue_);
    std::vector<AudioClip> sound;
    sound.swap(audioQueue_);
    std::optional<MouthCueTrack> cues;
    cues.swap(cuesQueue_);
    TakeAudioStore audio(project_.connection());
    const auto soundSamples = [&] {
        long long n = 0;
        for (const AudioClip& a : sound)
            n += static_cast<long long>(a.samples.size());
        return n;
    };
    try {
        // One transaction for the frames, the sound and the cues of the batch: the usual case.
        Transaction t(project_.connection());
        if (!batch.empty())
            project_.takes().append(id_, batch);
        for (const AudioClip& a : sound)
            audio.append(id_, a);
        if (cues)
            audio.setCues(id_, *cues);
        t.commit();
        frames_ += static_cast<long long>(batch.size());
        audioSamples_ += soundSamples();
        return;
    } catch (const Error&) {
        if (batch.size() + sound.size() <= 1 && !cues)
            throw;
    }
    // The batch did not fit (a full disk): frame by frame, then chunk by chunk, so everything that fits is kept; the
    // first write that does not ends the take with its error.
    for (const TakeFrame& f : batch) {
        project_.takes().append(id_, {f});
        ++frames_;
    }
    for (const AudioClip& a : sound) {
        audio.append(id_, a);
        audioSamples_ += static_cast<long long>(a.samples.size());
    }
    if (cues)
        audio.setCues(id_, *cues);
}

} // namespace coart::db
