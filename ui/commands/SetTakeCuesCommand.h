#pragma once
// SetTakeCuesCommand — a take's mouth cues replaced by an edited track (the take player's cue track: a cue given
// another shape from its context menu, a boundary dragged; core/lipsync/MouthCueEdits): keeps the track before
// and after and writes each through db/TakeAudioStore::setCues, one transaction per redo and undo.
#include "core/lipsync/MouthCue.h"
#include "ui/commands/DocumentCommand.h"

#include <QString>

namespace coart::ui {

class SetTakeCuesCommand : public DocumentCommand {
public:
    SetTakeCuesCommand(ProjectDocument& document, long long take, MouthCueTrack cues, const QString& text);
    void apply() override;
    void revert() override;

private:
    void store(const MouthCueTrack& cues);

    long long take_;
    MouthCueTrack before_, after_;
};

} // namespace coart::ui
