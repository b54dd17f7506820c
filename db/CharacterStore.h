#pragma once
// CharacterStore — 2D characters (core/render/Character.h, paper §6) with their art inside the project: the
// neutral face, each region's placement, mask and discretisation (states per muscle), and one PNG per state
// sample with its provenance (a hand-drawn file, or the clip and frame it was extracted from).
// Saving validates the character; loading checks every image's stored size against its record before decoding.
#include "core/render/Character.h"

#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct CharacterInfo {
    long long id = 0;
    std::string name;
    cv::Size size;
    int regions = 0;
    int samples = 0;
    long long bytes = 0; ///< size of the stored art
    std::string createdAt;
};

class CharacterStore {
public:
    explicit CharacterStore(Connection& c) : c_(c) {}

    /// Saves a character under its name; one of that name is replaced atomically (same id). Returns the id.
    long long save(const Character& character);
    Character load(long long id) const;
    std::vector<CharacterInfo> list() const;
    std::optional<CharacterInfo> find(const std::string& name) const;
    CharacterInfo get(long long id) const;
    void remove(long long id);

private:
    Connection& c_;
};

} // namespace coart::db
