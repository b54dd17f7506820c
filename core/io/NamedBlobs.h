#pragma once
// Named blobs — how the codecs of the stored types (db/ActorModelCodec.h, core/render/CharacterCodec.h) hand over
// the binary parts of a JSON document (matrices, images) and get them back, whatever the container: rows of a
// project file or entries of a zip pack.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace coart {

struct NamedBlob {
    std::string name;
    std::vector<std::uint8_t> bytes;
};

/// Where a decoder gets the blobs a document names. `read` returns the bytes of blob `name` (throwing
/// coart::Error when there is none); `where` says how an error names the blob (`what` is e.g. `region "nose"
/// basis B`).
struct BlobSource {
    std::function<std::vector<std::uint8_t>(const std::string& name, const std::string& what)> read;
    std::function<std::string(const std::string& name, const std::string& what)> where;
};

} // namespace coart
