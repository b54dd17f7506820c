#include "ui/commands/SetTakeCuesCommand.h"

#include "db/Project.h"
#include "db/TakeAudio.h"
#include "ui/ProjectDocument.h"

namespace coart::ui {

SetTakeCuesCommand::SetTakeCuesCommand(ProjectDocument& document, long long take, MouthCueTrack cues,
                                       const QString& text)
    : DocumentCommand(document, text), take_(take),
      before_(db::TakeAudioStore(document.project().connection()).cues(take)), after_(std::move(cues))
{
}

void SetTakeCuesCommand::apply() { store(after_); }

void SetTakeCuesCommand::revert() { store(before_); }

void SetTakeCuesCommand::store(const MouthCueTrack& cues)
{
    db::TakeAudioStore(project().connection()).setCues(take_, cues);
    document_.takeCuesStored(take_);
}

} // namespace coart::ui
