#include "fuzz/ZipMutator.h"

#include <zip.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace coart::fuzz {

namespace {

struct Entry {
    std::string name;
    std::vector<std::uint8_t> bytes;
};

// The archive's entries, or nothing when libzip cannot read it (the raw bytes are mutated then).
std::optional<std::vector<Entry>> unpack(const std::uint8_t* data, std::size_t size)
{
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* src = zip_source_buffer_create(data, size, 0, &error);
    if (!src)
        return std::nullopt;
    zip_t* z = zip_open_from_source(src, ZIP_RDONLY, &error);
    if (!z) {
        zip_source_free(src);
        return std::nullopt;
    }
    std::vector<Entry> entries;
    bool ok = true;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; ok && i < n && i < 4096; ++i) {
        zip_stat_t st;
        const char* name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
        zip_file_t* f = nullptr;
        ok = name && zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) == 0 && (st.valid & ZIP_STAT_SIZE) &&
             st.size <= (64u << 20) && (f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0)) != nullptr;
        if (!ok)
            break;
        Entry e{name, std::vector<std::uint8_t>(st.size)};
        ok = zip_fread(f, e.bytes.data(), st.size) == static_cast<zip_int64_t>(st.size);
        zip_fclose(f);
        entries.push_back(std::move(e));
    }
    zip_discard(z); // frees src too
    if (!ok || entries.empty())
        return std::nullopt;
    return entries;
}

// The entries as a zip, stored (no compression: the fuzzer's next mutation of the raw bytes then still hits data).
std::optional<std::vector<std::uint8_t>> pack(const std::vector<Entry>& entries)
{
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* out = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!out)
        return std::nullopt;
    zip_source_keep(out);
    zip_t* z = zip_open_from_source(out, ZIP_TRUNCATE, &error);
    if (!z) {
        zip_source_free(out); // the reference zip_source_keep added; the one below is the buffer's own
    }
    bool ok = z != nullptr;
    for (const Entry& e : entries) {
        if (!ok)
            break;
        zip_source_t* s = zip_source_buffer(z, e.bytes.data(), e.bytes.size(), 0);
        const zip_int64_t index = s ? zip_file_add(z, e.name.c_str(), s, ZIP_FL_ENC_UTF_8) : -1;
        if (index < 0) {
            zip_source_free(s);
            ok = false;
            break;
        }
        zip_set_file_compression(z, static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0);
    }
    if (z && (!ok || zip_close(z) != 0)) {
        zip_discard(z);
        ok = false;
    }
    std::vector<std::uint8_t> bytes;
    zip_stat_t st;
    if (ok && zip_source_stat(out, &st) == 0 && (st.valid & ZIP_STAT_SIZE) && zip_source_open(out) == 0) {
        bytes.resize(st.size);
        ok = zip_source_read(out, bytes.data(), st.size) == static_cast<zip_int64_t>(st.size);
        zip_source_close(out);
    } else {
        ok = false;
    }
    zip_source_free(out);
    if (!ok)
        return std::nullopt;
    return bytes;
}

bool isDescription(const std::string& name) { return name == "manifest.json" || name == "stack.xml"; }

} // namespace

std::size_t mutateZip(std::uint8_t* data, std::size_t size, std::size_t maxSize, unsigned int seed,
                      ByteMutator mutate)
{
    std::minstd_rand rng(seed);
    std::optional<std::vector<Entry>> entries;
    if (rng() % 8 != 0)
        entries = unpack(data, size);
    if (!entries)
        return mutate(data, size, maxSize);

    // The description half of the time, else any entry (a PNG, a matrix, the mimetype).
    std::size_t pick = rng() % entries->size();
    if (rng() % 2 == 0)
        for (std::size_t i = 0; i < entries->size(); ++i)
            if (isDescription((*entries)[i].name))
                pick = i;
    std::vector<std::uint8_t>& bytes = (*entries)[pick].bytes;
    if (bytes.empty())
        bytes.push_back(0); // libFuzzer's mutators want something to start from
    const std::size_t original = bytes.size();
    const std::size_t room = std::max<std::size_t>(original * 2, 256); // a mutation may grow the entry
    bytes.resize(room);
    bytes.resize(mutate(bytes.data(), original, room));
    const std::optional<std::vector<std::uint8_t>> packed = pack(*entries);
    if (!packed || packed->size() > maxSize)
        return mutate(data, size, maxSize);
    std::memcpy(data, packed->data(), packed->size());
    return packed->size();
}

} // namespace coart::fuzz
