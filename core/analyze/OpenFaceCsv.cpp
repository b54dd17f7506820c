#include "core/analyze/OpenFaceCsv.h"

#include "core/Error.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace coart {

const std::vector<FacsActionUnit>& facsActionUnits()
{
    // FACS (Ekman & Friesen) names the muscle behind each AU; the template's groups (DESIGN.md) are those muscles.
    // Two AUs share a template group where FACS splits one muscle that the template keeps whole: orbicularis
    // oculi (AU06 pars orbitalis, AU07 pars palpebralis) and the snarl group (AU09 with the nose wrinkle, AU10).
    // The jaw group (beyond the paper) is AU25 (lips part) and AU26 (jaw drop); OpenFace has no AU27 column.
    static const std::vector<FacsActionUnit> table = {
        {1, "inner brow raiser", {"frontalis-centre"}},
        {2, "outer brow raiser", {"frontalis-left", "frontalis-right"}},
        {4, "brow lowerer", {"corrugator-supercilii"}},
        {6, "cheek raiser", {"orbicularis-oculi-left", "orbicularis-oculi-right"}},
        {7, "lid tightener", {"orbicularis-oculi-left", "orbicularis-oculi-right"}},
        {9, "nose wrinkler", {"levator-labii-superioris"}},
        {10, "upper lip raiser", {"levator-labii-superioris"}},
        {12, "lip corner puller", {"zygomaticus-major-left", "zygomaticus-major-right"}},
        {14, "dimpler", {"buccinator-left", "buccinator-right"}},
        {15, "lip corner depressor", {"depressor-anguli-oris-left", "depressor-anguli-oris-right"}},
        {17, "chin raiser", {"mentalis"}},
        {25, "lips part", {"lips-apart-left", "lips-apart-right"}},
        {26, "jaw drop", {"jaw-drop"}},
        {45, "blink", {"eyelid-left", "eyelid-right"}},
    };
    return table;
}

std::string OpenFaceColumn::label() const
{
    char text[16];
    std::snprintf(text, sizeof text, "AU%02d", number);
    return text;
}

std::vector<OpenFaceColumn> openFaceColumns(const FaceTemplate& t)
{
    std::vector<OpenFaceColumn> columns;
    for (const FacsActionUnit& au : facsActionUnits()) {
        OpenFaceColumn c{au.number, {}};
        for (const std::string& m : au.muscles)
            if (const int i = t.muscleIndex(m); i >= 0)
                c.muscles.push_back(i);
        if (!c.muscles.empty())
            columns.push_back(std::move(c));
    }
    return columns;
}

std::string curvesToOpenFaceCsv(const FaceTemplate& t, const std::vector<CurveFrame>& frames,
                                const OpenFaceCsvOptions& o)
{
    const std::vector<OpenFaceColumn> columns = openFaceColumns(t);
    std::ostringstream out;
    out << "frame, face_id, timestamp, confidence, success";
    for (const auto& c : columns)
        out << ", " << c.label() << "_r";
    if (o.presence)
        for (const auto& c : columns)
            out << ", " << c.label() << "_c";
    out << '\n' << std::fixed;
    for (const CurveFrame& f : frames) {
        const FrameAnalysis& a = f.analysis;
        double confidence = 0;
        if (a.found && !a.regions.empty()) {
            for (const RegionState& s : a.regions)
                confidence += s.confidence;
            confidence /= static_cast<double>(a.regions.size());
        }
        std::vector<double> level(columns.size(), 0.0);
        for (std::size_t i = 0; i < columns.size(); ++i)
            for (int m : columns[i].muscles)
                if (static_cast<std::size_t>(m) < a.levels.size())
                    level[i] = std::max(level[i], a.levels[static_cast<std::size_t>(m)]);
        // OpenFace counts frames from 1 and writes the timestamp to 3 decimals, the rest to 2.
        out << f.frame + 1 << ", 0, " << std::setprecision(3) << f.time << ", " << std::setprecision(2)
            << confidence << ", " << (a.found ? 1 : 0);
        for (double v : level)
            out << ", " << 5.0 * std::clamp(v, 0.0, 1.0);
        if (o.presence)
            for (double v : level)
                out << ", " << (v >= o.presenceThreshold ? 1.0 : 0.0);
        out << '\n';
    }
    return out.str();
}

void writeOpenFaceCsvFile(const std::filesystem::path& path, const FaceTemplate& t,
                          const std::vector<CurveFrame>& frames, const OpenFaceCsvOptions& options)
{
    if (path.extension() != ".csv")
        throw Error(path.string() + ": OpenFace columns are written as CSV: the file must end in .csv");
    if (openFaceColumns(t).empty())
        throw Error(path.string() + ": template \"" + t.name +
                    "\" has no muscle with an OpenFace action unit (docs/curves-format.md), so no AU columns");
    writeTextFileAtomic(path, curvesToOpenFaceCsv(t, frames, options), "the curves file");
}

} // namespace coart
