#include "core/render/CharacterPack.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/ZipArchive.h"
#include "core/render/CharacterCodec.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace coart {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "coart-character-pack";
constexpr const char* kManifest = "manifest.json";

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// ---- reading ----------------------------------------------------------------------------------------------------

ZipReadLimits zipLimits(const PackLimits& limits)
{
    ZipReadLimits z;
    z.maxEntries = limits.maxEntries;
    z.maxTotalBytes = limits.maxTotalBytes;
    z.maxEntryBytes = [manifest = limits.maxManifestBytes, image = limits.maxImageBytes](const std::string& name) {
        return name == kManifest ? manifest : image;
    };
    z.kind = "character pack";
    return z;
}

} // namespace

void writeCharacterPack(const Character& c, const FaceTemplate& t, const fs::path& file)
{
    EncodedCharacter encoded;
    try {
        encoded = encodeCharacter(c, t);
    } catch (const Error& e) {
        throw Error(file.string() + ": " + e.what());
    }
    ZipWriter zip(file);
    // PNGs are already deflated: storing them keeps the pack as fast to read as a folder.
    for (NamedBlob& b : encoded.blobs)
        zip.add(b.name, std::move(b.bytes), false);
    json manifest = {{"format", kFormat}, {"version", 1}, {"template", t.name}};
    manifest.update(encoded.document);
    const std::string text = manifest.dump(1) + "\n";
    zip.add(kManifest, std::vector<uchar>(text.begin(), text.end()), true);
    zip.close();
}

Character readCharacterPack(const fs::path& file, const FaceTemplate& t, const PackLimits& limits,
                            const StepProgress& progress)
{
    const ZipReader zip(file, zipLimits(limits));
    // Every entry but the manifest is an image: that is the total the progress counts against.
    const long long images = std::max<long long>(1, static_cast<long long>(zip.names().size()) - 1);
    long long decoded = 0;
    if (!zip.has(kManifest))
        throw Error(zip.file() + ": no manifest.json: not a CoArt character pack");
    const std::vector<uchar> text = zip.read(kManifest, "the manifest");
    const std::string where = zip.file() + ": manifest.json";
    json m;
    try {
        m = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        throw Error(where + ": not valid JSON (" + e.what() + ")");
    }
    if (!jsonTagIs(m, "format", kFormat))
        throw Error(where + ": not a character pack manifest (\"format\" must be \"" + kFormat + "\")");
    if (jsonField<int>(m, "version", where) != 1)
        throw Error(where + ": unsupported version " + m["version"].dump() + " (this build reads version 1)");
    BlobSource blobs;
    blobs.read = [&](const std::string& name, const std::string& what) {
        reportStep(progress, decoded, images, zip.file());
        std::vector<std::uint8_t> bytes = zip.read(name, what);
        ++decoded;
        return bytes;
    };
    blobs.where = [&](const std::string& name, const std::string& what) {
        return zip.file() + ": entry " + inQuotes(name) + " (" + what + ")";
    };
    // The clip ids of the exporting project mean nothing here.
    Character c = decodeCharacter(m, blobs, t, where, false);
    reportStep(progress, decoded, images, zip.file());
    return c;
}

} // namespace coart
