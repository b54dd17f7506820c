// coart session — build a training session from one's own footage without writing JSON (issue 15): `new` makes
// the folder, `add` puts a clip of a gesture in it (several gestures may come from one long video, by frame
// range), `check` re-reads every video and rewrites the manifest. `coart train --session DIR/manifest.json`
// then takes it unchanged. The logic is core/model/SessionBuilder (the studio's training wizard calls it too).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/model/SessionBuilder.h"

#include <iostream>
#include <optional>
#include <regex>

namespace coart::cli {

namespace {

// "FIRST:LAST" (inclusive frame numbers); `option` names the flag in the message.
FrameRange parseRange(const std::string& text, const char* option)
{
    std::smatch m;
    static const std::regex pattern(R"((\d{1,9}):(\d{1,9}))");
    if (!std::regex_match(text, m, pattern))
        throw Error(std::string(option) + " \"" + text + "\" is not FIRST:LAST (frame numbers from 0, e.g. 12:45)");
    return {std::stoi(m[1]), std::stoi(m[2])};
}

std::optional<FrameRange> optionalRange(const std::string& text, const char* option)
{
    if (text.empty())
        return std::nullopt;
    return parseRange(text, option);
}

} // namespace

void addSessionCommand(CLI::App& app)
{
    auto* session = app.add_subcommand("session", "Build a training session from your own videos (new, add, check)");
    session->require_subcommand(1);
    static std::string actor, dir, gesture, video, range, bounded;

    auto* create = session->add_subcommand("new", "Create a session folder for an actor");
    create->add_option("--actor", actor, "Who is recorded")->required();
    create->add_option("--out", dir, "The session folder (created)")->required();
    create->callback([] {
        createSession(dir, actor, defaultTemplate());
        std::cout << dir << ": new session for \"" << actor << "\"; add clips with coart session add " << dir
                  << " --gesture neutral --video FILE\n";
    });

    auto* add = session->add_subcommand("add", "Add the clip of one gesture (or the neutral face) from a video");
    add->add_option("DIR", dir, "The session folder")->required();
    add->add_option("--gesture", gesture, "neutral, a template gesture (smile, eye-blink, …), gestures joined "
                                          "with + for a co-articulation gesture, or speech (a sentence read aloud: "
                                          "trains talking as talking, driving lips-apart and jaw-drop)")
        ->required();
    add->add_option("--video", video, "The video (linked or copied into the session folder)")->required();
    add->add_option("--range", range, "FIRST:LAST frames of the video to use (default: all)");
    add->add_option("--bounded", bounded, "ONSET:PEAK: the gesture's first non-neutral and first peak frame (default: "
                                          "detected in training)");
    add->callback([] {
        const SessionClip c = addSessionClip(
            dir, {gesture, video, optionalRange(range, "--range"), optionalRange(bounded, "--bounded")}, defaultTemplate());
        const FrameRange used = c.range.value_or(FrameRange{0, c.frames - 1});
        std::cout << dir << ": clip \"" << c.name << "\" (" << c.gesture << "), frames " << used.first << ":"
                  << used.last << " of " << c.file << " (" << c.frames << " frames, " << c.fps << " fps, "
                  << c.size.width << "x" << c.size.height << ")\n";
    });

    auto* check = session->add_subcommand("check", "Re-read every clip's video, check the ranges, rewrite the manifest");
    check->add_option("DIR", dir, "The session folder")->required();
    check->callback([] {
        const SessionCheckReport r = checkSession(dir, defaultTemplate());
        for (const std::string& line : r.notes)
            std::cout << "  " << line << "\n";
        std::cout << dir << "/manifest.json: ready for coart train PROJECT --actor " << r.manifest.actor
                  << " --session " << dir << "/manifest.json\n";
    });
}

} // namespace coart::cli
