#include "fuzz/FuzzReaders.h"

#include "core/Error.h"
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"
#include "core/live/BlendshapeMapping.h"
#include "core/live/BlendshapeMappingJson.h"
#include "core/model/FaceTemplate.h"
#include "core/model/SessionManifest.h"
#include "core/model/TemplateJson.h"
#include "core/model/TruthCsv.h"
#include "core/render/CharacterFolder.h"
#include "core/render/CharacterPack.h"
#include "core/render/CurvesCsv.h"
#ifndef COART_FUZZ_NO_DB
#include "db/ActorPack.h"
#include "db/Project.h"
#endif

#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace coart::fuzz {

namespace {

namespace fs = std::filesystem;

// One scratch folder per process (fuzzers run several processes with -jobs; the tests run in parallel), in
// /dev/shm when there is one: the targets write every input to a file, and a RAM disk keeps that from being the
// bottleneck. Removed at exit.
const fs::path& scratch()
{
    static const fs::path dir = [] {
        std::error_code ec;
        const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        fs::path d = base / ("coart-fuzz-" + std::to_string(::getpid()));
        fs::remove_all(d, ec);
        fs::create_directories(d);
        std::atexit([] {
            std::error_code e;
            fs::remove_all(scratch(), e);
        });
        return d;
    }();
    return dir;
}

void writeBytes(const fs::path& file, const std::uint8_t* data, std::size_t size)
{
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!f)
        throw std::runtime_error("fuzz: cannot write the input to " + file.string());
}

const FaceTemplate& faceTemplate()
{
    static const FaceTemplate t = defaultTemplate();
    return t;
}

// The character folder target reads the bundled character's folder (its SVG art) with the fuzzed manifest.json in
// place of its own. SVG rendering is Qt's business, not ours, so a stand-in rasteriser returns a blank image of
// the asked size (refusing absurd sizes as a real rasteriser would run out of memory on them).
const fs::path& characterFolder()
{
    static const fs::path dir = [] {
        const fs::path d = scratch() / "character";
        fs::copy(fs::path(COART_FUZZ_SOURCE_DIR) / "characters" / "pip", d, fs::copy_options::recursive);
        return d;
    }();
    return dir;
}

cv::Mat blankSvg(const std::string&, cv::Size size)
{
    if (size.width <= 0 || size.height <= 0 || size.width > 2048 || size.height > 2048)
        throw std::runtime_error("the fuzz rasteriser draws at most 2048x2048");
    return cv::Mat(size, CV_8UC4, cv::Scalar(255, 255, 255, 255));
}

#ifndef COART_FUZZ_NO_DB
std::vector<std::uint8_t> readBytes(const fs::path& file)
{
    std::ifstream f(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The bytes of an empty project made by this build: each project-based input starts from the same file.
const std::vector<std::uint8_t>& emptyProject()
{
    static const std::vector<std::uint8_t> bytes = [] {
        const fs::path file = scratch() / "empty.coart";
        { db::Project::create(file); }
        return readBytes(file);
    }();
    return bytes;
}

// Writes `data` as the project file `file`, without the write-ahead log of an earlier input.
void placeProject(const fs::path& file, const std::uint8_t* data, std::size_t size)
{
    std::error_code ec;
    for (const char* suffix : {"-wal", "-shm", "-journal"})
        fs::remove(file.string() + suffix, ec);
    writeBytes(file, data, size);
}

// Everything a project holds, loaded as the studio's project tree and the CLI's commands would.
void loadEverything(const db::Project& p)
{
    (void)p.faceTemplate();
    (void)p.settings();
    (void)p.info(false);
    for (const db::Actor& a : p.actors().list())
        for (const db::Session& s : p.actors().sessions(a.id))
            for (const db::Clip& c : p.clips().list(s.id))
                (void)p.clips().ranges(c.id);
    for (const db::ModelInfo& m : p.models().list())
        (void)p.models().load(m.id);
    for (const db::CharacterInfo& c : p.characters().list())
        (void)p.characters().load(c.id);
    for (const db::TakeInfo& t : p.takes().list())
        (void)p.takes().load(t.id);
}

#endif

// A layered drawing read and made a character, as `coart character import-layered` does.
void readLayeredDrawing(const fs::path& f)
{
    const LayeredImage art = readLayeredFile(f);
    (void)importLayeredAsNew(art, "drawn", faceTemplate());
}

struct Target {
    const char* file; // the name of the input file in the scratch folder
    bool zip;
    std::function<void(const fs::path& input)> read;
};

const std::map<std::string, Target>& targets()
{
    static const std::map<std::string, Target> all = {
        {"session-manifest", {"manifest.json", false, [](const fs::path& f) { (void)loadSessionManifest(f); }}},
        {"template-json", {"template.json", false, [](const fs::path& f) { (void)loadTemplateFile(f); }}},
        {"character-folder", {"", false, [](const fs::path&) {
             (void)loadCharacterFolder(characterFolder(), blankSvg, faceTemplate());
         }}},
        {"character-pack", {"pack.zip", true, [](const fs::path& f) { (void)readCharacterPack(f, faceTemplate()); }}},
        {"curves-csv", {"curves.csv", false, [](const fs::path& f) { (void)readCurvesCsv(f, faceTemplate()); }}},
        {"truth-csv", {"truth.csv", false, [](const fs::path& f) { (void)loadTruthCsv(f); }}},
        {"osc-mapping", {"mapping.json", false, [](const fs::path& f) {
             const BlendshapeMapping m = loadBlendshapeMappingFile(f, faceTemplate());
             const BlendshapeEvaluator e(m, faceTemplate(), f.string());
             (void)e.evaluate(std::vector<double>(faceTemplate().muscles.size(), 0.5));
         }}},
        {"layered-art", {"drawing.ora", true, readLayeredDrawing}},
        // PSD/PSB alone, mutated byte-wise (core/art's own reader: headers, lengths, compressed channels).
        {"layered-psd", {"drawing.psd", false, readLayeredDrawing}},
#ifndef COART_FUZZ_NO_DB
        {"actor-pack", {"actor.zip", true, [](const fs::path& f) {
             const fs::path project = scratch() / "import.coart";
             const std::vector<std::uint8_t>& empty = emptyProject();
             placeProject(project, empty.data(), empty.size());
             db::Project p = db::Project::open(project);
             (void)db::importActorPack(p, f);
         }}},
        {"project-file", {"project.coart", false, [](const fs::path& f) {
             loadEverything(db::Project::open(f, db::Project::Access::ReadOnly));
         }}},
#endif
    };
    return all;
}

const Target& target(const std::string& name)
{
    const auto it = targets().find(name);
    if (it == targets().end())
        throw std::invalid_argument("fuzz: no target \"" + name + "\"");
    return it->second;
}

} // namespace

const std::vector<std::string>& targetNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, t] : targets())
            n.push_back(name);
        return n;
    }();
    return names;
}

bool isZipTarget(const std::string& name) { return target(name).zip; }

fs::path inputPath(const std::string& name)
{
    const Target& t = target(name);
    return *t.file ? scratch() / t.file : characterFolder() / "manifest.json";
}

void readInput(const std::string& name, const std::uint8_t* data, std::size_t size)
{
    const Target& t = target(name);
    const fs::path file = inputPath(name);
#ifndef COART_FUZZ_NO_DB
    if (name == "project-file") {
        placeProject(file, data, size);
        return t.read(file);
    }
#endif
    writeBytes(file, data, size);
    t.read(file);
}

} // namespace coart::fuzz
