#include "db/ActorPack.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/ZipArchive.h"
#include "db/ActorModelCodec.h"
#include "db/MatrixBlob.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <random>

namespace coart::db {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "coart-actor-pack";
constexpr const char* kManifest = "manifest.json";
// Version 2: the neutral reference face is an entry of its own (normalisation.neutral_reference names it), no
// longer base64 inside the manifest; version 1 packs are read as they are.
constexpr int kPackVersion = 2;
constexpr const char* kMatrixEncoding = "camx-1"; // db/MatrixBlob.h, version 1

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// One stage of a long operation as a share [from, to] of the caller's progress, in `steps` equal steps; never
// reports a smaller fraction than before.
class StageProgress {
public:
    StageProgress(const ActorPackProgress& fn, double from, double to, std::size_t steps)
        : fn_(fn), from_(from), to_(to), steps_(std::max<std::size_t>(steps, 1))
    {
        at(0);
    }
    void step() { at(static_cast<double>(++done_) / static_cast<double>(steps_)); }
    void at(double fraction)
    {
        const double f = from_ + (to_ - from_) * std::clamp(fraction, 0.0, 1.0);
        if (fn_ && f >= last_) {
            last_ = f;
            fn_(f);
        }
    }

private:
    const ActorPackProgress& fn_;
    double from_, to_;
    std::size_t steps_, done_ = 0;
    double last_ = -1;
};

// ---- the pack's contents, as read (nothing in it refers to a project yet) ----------------------------------------

struct PackClip {
    Clip clip;                       // id/session unused; name, gesture, sourceFile, video, bytes, crc
    std::vector<GestureRange> ranges; // clip id unused
    std::vector<std::uint8_t> media;
};

struct PackSession {
    std::string name;
    std::vector<PackClip> clips;
};

struct PackContents {
    std::string actor, notes;
    std::vector<std::pair<std::string, ActorModel>> models; // name, model
    std::vector<PackSession> sessions;
};

// ---- writing ----------------------------------------------------------------------------------------------------

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

// The media entry keeps the source file's extension when it is a plain one, so unzipped clips still play.
std::string mediaEntryName(std::size_t session, std::size_t clip, const std::string& sourceFile)
{
    std::string ext = fs::path(sourceFile).extension().string();
    const bool plain = ext.size() >= 2 && ext.size() <= 8 &&
                       std::all_of(ext.begin() + 1, ext.end(), [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)); });
    return "clips/" + std::to_string(session) + "/" + std::to_string(clip) + (plain ? ext : ".bin");
}

// The model as the one model codec writes it (db/ActorModelCodec.h), its blobs as entries under models/M/.
json modelJson(ZipWriter& zip, std::size_t index, const std::string& name, const ActorModel& m)
{
    EncodedModel encoded;
    try {
        encoded = encodeActorModel(m, "models/" + std::to_string(index) + "/");
    } catch (const Error& e) {
        throw Error(zip.file() + ": model " + inQuotes(name) + ", " + e.what());
    }
    for (NamedBlob& b : encoded.blobs)
        zip.add(b.name, std::move(b.bytes), b.name.ends_with(".camx")); // PNGs are deflated already
    encoded.document["name"] = name;
    return std::move(encoded.document);
}

json sessionsJson(ZipWriter& zip, const Project& project, long long actorId, StageProgress& progress)
{
    const ClipStore clips = project.clips();
    json sessions = json::array();
    const auto list = project.actors().sessions(actorId);
    for (std::size_t s = 0; s < list.size(); ++s) {
        json cj = json::array();
        const auto sessionClips = clips.list(list[s].id);
        for (std::size_t c = 0; c < sessionClips.size(); ++c) {
            const Clip& clip = sessionClips[c];
            const std::string entry = mediaEntryName(s, c, clip.sourceFile);
            zip.add(entry, clips.media(clip.id), false); // media() verifies the stored checksum
            progress.step();
            json ranges = json::array();
            for (const GestureRange& r : clips.ranges(clip.id))
                ranges.push_back({{"gesture", r.gesture},
                                  {"kind", r.kind == GestureRange::Kind::Manual ? "manual" : "automatic"},
                                  {"first_frame", r.firstFrame},
                                  {"peak_frame", r.peakFrame}});
            cj.push_back({{"name", clip.name},
                          {"gesture", clip.gesture},
                          {"source_file", clip.sourceFile},
                          {"media", entry},
                          {"bytes", clip.mediaBytes},
                          {"crc32", clip.mediaCrc32},
                          {"video",
                           {{"frames", clip.video.frameCount},
                            {"fps", clip.video.fps},
                            {"size", {clip.video.size.width, clip.video.size.height}}}},
                          {"ranges", ranges}});
        }
        sessions.push_back({{"name", list[s].name}, {"clips", cj}});
    }
    return sessions;
}

// ---- reading ----------------------------------------------------------------------------------------------------

ZipReadLimits zipLimits(const ActorPackLimits& l)
{
    ZipReadLimits z;
    z.maxEntries = l.maxEntries;
    z.maxTotalBytes = l.maxTotalBytes;
    z.maxEntryBytes = [l](const std::string& name) {
        if (name == kManifest)
            return l.maxManifestBytes;
        return name.rfind("clips/", 0) == 0 ? l.maxClipBytes : l.maxMatrixBytes;
    };
    z.kind = "actor pack";
    return z;
}

json readManifest(const ZipReader& zip)
{
    if (!zip.has(kManifest))
        throw Error(zip.file() + ": no manifest.json: not a CoArt pack");
    const std::vector<std::uint8_t> text = zip.read(kManifest, "the manifest");
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        throw Error(zip.file() + ": manifest.json: not valid JSON (" + e.what() + ")");
    }
}

ActorModel readModel(const ZipReader& zip, const json& mj, const std::string& actor, const std::string& who)
{
    BlobSource blobs;
    blobs.read = [&](const std::string& entry, const std::string& what) { return zip.read(entry, what); };
    blobs.where = [&](const std::string& entry, const std::string& what) {
        return zip.file() + ": entry " + inQuotes(entry) + " (" + what + ")";
    };
    return decodeActorModel(mj, blobs, actor, who);
}

std::vector<PackSession> readSessions(const ZipReader& zip, const json& manifest, const std::string& where,
                                      StageProgress& progress)
{
    std::vector<PackSession> sessions;
    if (!manifest.contains("sessions"))
        return sessions;
    for (const json& sj : jsonArray(manifest, "sessions", where, false)) {
        PackSession s;
        s.name = jsonField<std::string>(sj, "name", where + ", a session");
        const std::string swho = where + ", session " + inQuotes(s.name);
        for (const json& cj : jsonArray(sj, "clips", swho, false)) {
            PackClip c;
            c.clip.name = jsonField<std::string>(cj, "name", swho + ", a clip");
            const std::string cwho = swho + ", clip " + inQuotes(c.clip.name);
            c.clip.gesture = jsonField<std::string>(cj, "gesture", cwho);
            c.clip.sourceFile = jsonField<std::string>(cj, "source_file", cwho);
            c.clip.mediaBytes = jsonField<long long>(cj, "bytes", cwho);
            c.clip.mediaCrc32 = jsonField<std::uint32_t>(cj, "crc32", cwho);
            const json video = cj.value("video", json());
            c.clip.video.frameCount = jsonField<int>(video, "frames", cwho + " video");
            c.clip.video.fps = jsonField<double>(video, "fps", cwho + " video");
            const auto size = jsonField<std::vector<int>>(video, "size", cwho + " video");
            if (size.size() != 2 || size[0] <= 0 || size[1] <= 0 || size[0] > 16384 || size[1] > 16384 ||
                c.clip.video.frameCount < 0 || !std::isfinite(c.clip.video.fps) || c.clip.video.fps < 0)
                throw Error(cwho + ": implausible video description " + video.dump());
            c.clip.video.size = {size[0], size[1]};
            const std::string entry = jsonField<std::string>(cj, "media", cwho);
            c.media = zip.read(entry, "clip " + inQuotes(c.clip.name) + " media");
            const std::string ewhere = zip.file() + ": entry " + inQuotes(entry) + " (clip " + inQuotes(c.clip.name) + ")";
            if (static_cast<long long>(c.media.size()) != c.clip.mediaBytes)
                throw Error(ewhere + ": " + std::to_string(c.media.size()) + " bytes, the manifest says " +
                            std::to_string(c.clip.mediaBytes));
            if (crc32(c.media.data(), c.media.size()) != c.clip.mediaCrc32)
                throw Error(ewhere + ": checksum mismatch (damaged media)");
            for (const json& rj : jsonArray(cj, "ranges", cwho, false)) {
                GestureRange r;
                r.gesture = jsonField<std::string>(rj, "gesture", cwho + ", a range");
                const std::string kind = jsonField<std::string>(rj, "kind", cwho + ", a range");
                if (kind != "manual" && kind != "automatic")
                    throw Error(cwho + ": range kind " + inQuotes(kind) + " is not manual or automatic");
                r.kind = kind == "manual" ? GestureRange::Kind::Manual : GestureRange::Kind::Automatic;
                r.firstFrame = jsonField<int>(rj, "first_frame", cwho + ", a range");
                r.peakFrame = jsonField<int>(rj, "peak_frame", cwho + ", a range");
                c.ranges.push_back(r);
            }
            s.clips.push_back(std::move(c));
            progress.step();
        }
        sessions.push_back(std::move(s));
    }
    return sessions;
}

std::size_t clipCount(const json& manifest)
{
    std::size_t n = 0;
    if (manifest.contains("sessions") && manifest.at("sessions").is_array())
        for (const json& s : manifest.at("sessions"))
            if (s.is_object() && s.contains("clips") && s.at("clips").is_array())
                n += s.at("clips").size();
    return n;
}

PackContents readPack(const fs::path& file, const ActorPackLimits& limits, const ActorPackProgress& report)
{
    const ZipReader zip(file, zipLimits(limits));
    const json m = readManifest(zip);
    const std::string where = zip.file() + ": manifest.json";
    if (!jsonTagIs(m, "format", kFormat))
        throw Error(where + ": not an actor pack manifest (\"format\" must be \"" + kFormat + "\")");
    const int version = jsonField<int>(m, "version", where);
    if (version != 1 && version != kPackVersion)
        throw Error(where + ": unsupported version " + m["version"].dump() + " (this build reads versions 1 and 2)");
    if (!jsonTagIs(m, "matrix_encoding", kMatrixEncoding))
        throw Error(where + ": unsupported matrix encoding " + m.value("matrix_encoding", json()).dump() +
                    " (this build reads \"" + kMatrixEncoding + "\")");
    PackContents p;
    p.actor = jsonField<std::string>(m, "actor", where);
    if (p.actor.empty())
        throw Error(where + ": \"actor\" is empty");
    p.notes = jsonOptional<std::string>(m, "notes", "", where);
    const std::string who = where + ": actor " + inQuotes(p.actor);
    const json& models = jsonArray(m, "models", who, true);
    StageProgress progress(report, 0, 0.5, models.size() + clipCount(m));
    for (const json& mj : models) {
        const std::string name = jsonField<std::string>(mj, "name", who + ", a model");
        if (name.empty())
            throw Error(who + ": a model has an empty name");
        for (const auto& [other, model] : p.models)
            if (other == name)
                throw Error(who + ": model " + inQuotes(name) + " appears more than once");
        p.models.emplace_back(name, readModel(zip, mj, p.actor, who + ", model " + inQuotes(name)));
        progress.step();
    }
    p.sessions = readSessions(zip, m, who, progress);
    return p;
}

// ---- importing --------------------------------------------------------------------------------------------------

std::string muscleList(const FaceTemplate& t)
{
    std::string s;
    for (const auto& m : t.muscles)
        s += (s.empty() ? "" : ", ") + m.name;
    return s;
}

std::string regionMuscles(const FaceTemplate& t, const Region& r)
{
    std::string s;
    for (int m : r.muscles)
        s += (s.empty() ? "" : ", ") + t.muscles[static_cast<std::size_t>(m)].name;
    return "[" + s + "]";
}

// The model's template must describe the same face as the project's: the same muscles in the same order (muscle
// levels are indexed by position everywhere: curves, characters, takes) and the same regions with the same
// muscles. Masks may differ: training may refine them.
void checkTemplateMatch(const FaceTemplate& project, const FaceTemplate& model, const std::string& who)
{
    const std::string prefix = who + " does not match the project's template " + inQuotes(project.name) + ": ";
    if (project.muscles.size() != model.muscles.size())
        throw Error(prefix + std::to_string(model.muscles.size()) + " muscles (" + muscleList(model) + ") against " +
                    std::to_string(project.muscles.size()) + " (" + muscleList(project) + ")");
    for (std::size_t i = 0; i < project.muscles.size(); ++i)
        if (project.muscles[i].name != model.muscles[i].name)
            throw Error(prefix + "muscle " + std::to_string(i) + " is " + inQuotes(model.muscles[i].name) +
                        ", the project's is " + inQuotes(project.muscles[i].name));
    for (const Region& r : model.regions) {
        const int pr = project.regionIndex(r.name);
        if (pr < 0)
            throw Error(prefix + "region " + inQuotes(r.name) + " is not in the project's template");
        const Region& other = project.regions[static_cast<std::size_t>(pr)];
        if (other.muscles != r.muscles)
            throw Error(prefix + "region " + inQuotes(r.name) + " has muscles " + regionMuscles(model, r) +
                        ", the project's " + regionMuscles(project, other));
    }
    for (const Region& r : project.regions)
        if (model.regionIndex(r.name) < 0)
            throw Error(prefix + "the project's region " + inQuotes(r.name) + " is missing");
}

// A private folder for the clips being imported (ClipStore imports from files), removed however the import ends.
struct ScratchFolder {
    fs::path path;
    ScratchFolder()
    {
        std::random_device rd;
        path = fs::temp_directory_path() / ("coart-actor-import-" + std::to_string(rd()) + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~ScratchFolder()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
};

fs::path writeScratch(const fs::path& folder, std::size_t index, const PackClip& c)
{
    // The clip keeps its source file's name in the project; only the name part is used, never a folder.
    std::string name = fs::path(c.clip.sourceFile).filename().string();
    if (name.empty() || name == "." || name == ".." || !unsafeZipEntryName(name).empty())
        name = "clip.bin";
    const fs::path dir = folder / std::to_string(index);
    fs::create_directories(dir);
    const fs::path file = dir / name;
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(c.media.data()), static_cast<std::streamsize>(c.media.size()));
    if (!out.flush())
        throw Error(file.string() + ": cannot write the clip \"" + c.clip.name + "\" for import");
    return file;
}

} // namespace

void exportActorPack(const Project& project, const std::string& actor, const fs::path& file,
                     const ActorPackExportOptions& options)
{
    std::error_code ec;
    if (fs::equivalent(project.path(), file, ec))
        throw Error(file.string() + ": is the project itself; the pack needs a file of its own");
    const auto a = project.actors().find(actor);
    if (!a)
        throw Error(project.path().string() + ": no actor " + inQuotes(actor));
    const auto models = project.models().list(a->id);
    if (models.empty())
        throw Error(project.path().string() + ": actor " + inQuotes(actor) +
                    " has no trained model to export (train one with coart train)");
    std::size_t clips = 0;
    if (options.withClips)
        for (const Session& s : project.actors().sessions(a->id))
            clips += project.clips().list(s.id).size();
    // Collecting the entries is the first part; writing (compressing) the zip the rest.
    StageProgress progress(options.progress, 0, 0.3, models.size() + clips);
    ZipWriter zip(file);
    json mj = json::array();
    for (std::size_t i = 0; i < models.size(); ++i) {
        mj.push_back(modelJson(zip, i, models[i].name, project.models().load(models[i].id)));
        progress.step();
    }
    json manifest = {{"format", kFormat},
                     {"version", kPackVersion},
                     {"matrix_encoding", kMatrixEncoding},
                     {"actor", a->name},
                     {"notes", a->notes},
                     {"template", project.faceTemplate().name},
                     {"models", mj}};
    if (options.withClips)
        manifest["sessions"] = sessionsJson(zip, project, a->id, progress);
    zip.add(kManifest, bytesOf(manifest.dump(1) + "\n"), true);
    StageProgress writing(options.progress, 0.3, 1.0, 1);
    zip.close([&](double done) { writing.at(done); });
    writing.at(1);
}

std::string importActorPack(Project& project, const fs::path& file, const ActorPackImportOptions& options)
{
    // Everything is read and checked before the project is touched.
    PackContents p = readPack(file, options.limits, options.progress);
    const std::string name = options.rename.empty() ? p.actor : options.rename;
    const std::string target = project.path().string();
    if (project.actors().find(name))
        throw Error(target + ": there is already an actor " + inQuotes(name) + "; import " + file.string() +
                    " under another name (coart import --rename NEW)");
    const FaceTemplate projectTemplate = project.faceTemplate();
    for (const auto& [modelName, model] : p.models)
        checkTemplateMatch(projectTemplate, model.faceTemplate,
                           file.string() + ": actor " + inQuotes(p.actor) + ", model " + inQuotes(modelName));
    std::optional<ScratchFolder> scratch;
    if (!p.sessions.empty())
        scratch.emplace();

    std::size_t clipsInPack = 0;
    for (const PackSession& s : p.sessions)
        clipsInPack += s.clips.size();
    StageProgress progress(options.progress, 0.5, 1.0, clipsInPack + p.models.size() + 1);

    Transaction t(project.connection());
    ActorStore actors = project.actors();
    const long long actorId = actors.add(name, p.notes);
    ClipStore clips = project.clips();
    std::size_t n = 0;
    for (const PackSession& s : p.sessions) {
        const long long session = actors.addSession(actorId, s.name);
        for (const PackClip& c : s.clips) {
            const fs::path media = writeScratch(scratch->path, n++, c);
            const long long clip = clips.import(session, c.clip.name, c.clip.gesture, media, c.clip.video);
            for (GestureRange r : c.ranges) {
                r.clip = clip;
                clips.setRange(r);
            }
            progress.step();
        }
    }
    ModelStore models = project.models();
    for (auto& [modelName, model] : p.models) {
        model.actor = name;
        models.save(actorId, modelName, model);
        progress.step();
    }
    t.commit();
    progress.step();
    return name;
}

bool isActorPack(const fs::path& file)
{
    try {
        const ZipReader zip(file, zipLimits(ActorPackLimits()));
        const json m = readManifest(zip);
        return jsonTagIs(m, "format", kFormat);
    } catch (const Error&) {
        return false;
    }
}

} // namespace coart::db
