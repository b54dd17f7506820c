#pragma once
// The options that say how muscle curves are written — `--out F.csv|F.json`, `--columns coart|openface`,
// `--au-threshold`, `--no-au-presence` — shared by `coart analyze --out` and `coart take export`, so a take
// exports exactly the file the analysis would have written.
#include "core/analyze/Curves.h"
#include "core/analyze/OpenFaceCsv.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace coart::cli {

struct CurvesOutput {
    std::string out, columns = "coart";
    double auThreshold = 0.2;
    bool noAuPresence = false;

    /// `outHelp` describes --out (required or not is the command's business).
    CLI::Option* addOptions(CLI::App* cmd, const std::string& outHelp)
    {
        CLI::Option* o = cmd->add_option("--out", out, outHelp);
        cmd->add_option("--columns", columns, "CSV columns: coart, or openface (OpenFace 2.x names: AUxx_r, AUxx_c; "
                                              "docs/curves-format.md)")
            ->check(CLI::IsMember({"coart", "openface"}))
            ->capture_default_str();
        cmd->add_option("--au-threshold", auThreshold, "openface: muscle level (0..1) at which an AUxx_c is 1")
            ->check(CLI::Range(0.0, 1.0))
            ->capture_default_str();
        cmd->add_flag("--no-au-presence", noAuPresence, "openface: no AUxx_c presence columns");
        return o;
    }

    /// Writes `frames` to --out (atomically); `entries` names each region's entries (entryNames(model)).
    void write(const FaceTemplate& t, const std::vector<std::vector<std::string>>& entries,
               const std::vector<CurveFrame>& frames) const
    {
        if (columns == "openface")
            writeOpenFaceCsvFile(out, t, frames, {!noAuPresence, auThreshold});
        else
            writeCurvesFile(out, t, entries, frames);
    }
};

} // namespace coart::cli
