// coart — the CoArt Studio command line. Everything the studio can do is possible from here.
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/Version.h"
#include "core/io/FrameHeap.h"
#include "core/io/PrintableText.h"
#include "db/SqliteVersion.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
    // Errors reach the user as one line naming the file (below); FFmpeg's own log lines about the same damage
    // ("File ended prematurely", "moov atom not found") would make it several. A user who wants them sets
    // OPENCV_FFMPEG_LOGLEVEL (FFmpeg's levels: 16 errors, 24 warnings) and this leaves it alone.
    setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0); // AV_LOG_QUIET
    coart::keepHeapForFrames(); // per-frame buffers stay in the heap (core/io/FrameHeap.h)
    CLI::App app{"coart — co-articulation region analysis for control of 2D characters"};
    app.require_subcommand(1);
    app.set_version_flag("--version",
                         std::string("coart ") + coart::kFullVersion + " (SQLite " + coart::db::sqliteVersion() + ")");
    coart::cli::addTemplateCommand(app);
    coart::cli::addDemoCommand(app);
    coart::cli::addTrainCommand(app);
    coart::cli::addAnalyzeCommand(app);
    coart::cli::addEvalCommand(app);
    coart::cli::addSynthCommand(app);
    coart::cli::addAlignCommand(app);
    coart::cli::addCharacterCommand(app);
    coart::cli::addRenderCommand(app);
    coart::cli::addNewCommand(app);
    coart::cli::addInfoCommand(app);
    coart::cli::addExportCommand(app);
    coart::cli::addImportCommand(app);
    coart::cli::addOscMappingCommand(app);
    coart::cli::addTakeCommand(app);
    coart::cli::addSessionCommand(app);
    coart::cli::addLipsyncCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        // One line, naming the command: what went wrong and where.
        std::string command;
        for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
            sub = sub->get_subcommands().front();
            command += " " + sub->get_name();
        }
        // The message may quote bytes of a corrupt input: escaped, so stderr stays one line of valid UTF-8.
        std::cerr << "coart" << command << ": " << coart::printableText(e.what()) << "\n";
        return 1;
    }
    return 0;
}
