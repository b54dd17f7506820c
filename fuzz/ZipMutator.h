#pragma once
// ZipMutator — structure-aware mutation for the targets whose input is a zip (packs, OpenRaster). A byte flip in a
// zip almost always lands in compressed data and is refused by the entry's CRC-32 before our code sees it, so
// blind mutation never reaches the manifest parser. This mutator unpacks the archive, mutates one entry's
// uncompressed bytes (the manifest or stack.xml half of the time) and packs the result again, stored, with
// correct CRCs; now and then it mutates the raw archive instead, to keep fuzzing the zip layer too.
#include <cstddef>
#include <cstdint>

namespace coart::fuzz {

/// The byte mutator to apply to an entry (libFuzzer's LLVMFuzzerMutate): mutates data[0, size) in place within
/// maxSize bytes and returns the new size.
using ByteMutator = std::size_t (*)(std::uint8_t* data, std::size_t size, std::size_t maxSize);

/// Mutates the archive data[0, size) within maxSize bytes as described above; returns the new size.
std::size_t mutateZip(std::uint8_t* data, std::size_t size, std::size_t maxSize, unsigned int seed,
                      ByteMutator mutate);

} // namespace coart::fuzz
