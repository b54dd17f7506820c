#pragma once
// The project files of tests/data/schema/ (one per released schema version, tests/data/schema/README.md): what
// they hold and how tests/make_schema_fixture.cpp writes them. Each holds an actor with notes, a session with a
// clip (a real FFV1 video) and its gesture ranges, a trained model with a neutral reference face, a character
// with states, samples and provenance (one from the clip), a take (with analysis states from version 3 on) and
// an unfinished wizard session (version 4 on), the take's sound and mouth cues (version 8 on), over the face
// template of its time.
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"
#include "core/model/ActorModel.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "db/TakeStore.h"

#include <filesystem>
#include <string>

namespace coart::test {

/// The template a version's file was made with: regions eye-left and chin (with their muscles and gestures) of
/// the 16-muscle default (tests/data/template-16.json) before version 5, of today's default from version 5 on.
/// `sourceDir` is the repository.
FaceTemplate schemaFixtureTemplate(int version, const std::filesystem::path& sourceDir);

/// Actor "ann"'s model: every region of `t` trained on an 8x8 toy region (PCA, testing::toyActorModel), landmarks with a reference face.
ActorModel schemaFixtureModel(const FaceTemplate& t);
/// Character "fox" on a 32x32 canvas: two regions of `t`, two states per muscle; state 1 of the first muscle
/// was extracted from clip `clip`, frame 3. From schema `version` 7 on it has mouth shapes A-F and X over an area
/// of its own (fox has no mouth region), shape B extracted from the clip, frame 5.
Character schemaFixtureCharacter(const FaceTemplate& t, long long clip, int version);
/// Take "performance": 12 frames at 30 fps of `t`'s muscles; with region states when `analysed`.
db::Take schemaFixtureTake(const FaceTemplate& t, long long model, long long character, bool analysed);

/// The take's sound from version 8 on: 0.5 s of a 440 Hz tone at 16 kHz starting 0.02 s into the take, stored as
/// two chunks (0.25 s each), every sample a multiple of 1/32768 (so it reads back exactly).
AudioClip schemaFixtureTakeAudio();
/// Its mouth cues: X, A, D, F, X over 0.4 s.
MouthCueTrack schemaFixtureTakeCues();

/// Writes a project of schema `version` (1 .. currentSchemaVersion()) at `file`, which must not exist, with the
/// data above. The current version is written by this build's Project and stores; an older one from the frozen
/// DDL of db/Schema.cpp (migrate(c, 0, version)), by the stores for the tables whose layout has not changed since
/// and by that version's own SQL for the ones that have. The file is compacted (1 KiB pages) to stay small.
void writeSchemaFixture(const std::filesystem::path& file, int version, const std::filesystem::path& sourceDir);

} // namespace coart::test
