#pragma once
// FuzzReaders — every reader of untrusted input, fed one input's bytes the way a user's file reaches it. Shared by
// the libFuzzer targets (fuzz/FuzzMain.cpp, `make fuzz`) and the regression test of what they found
// (tests/test_fuzz_regressions.cpp over tests/data/fuzz/TARGET/*), so a crash input replays through exactly the
// code the fuzzer ran.
//
// The fuzz build also compiles it with COART_FUZZ_NO_DB, for the targets that need no project (so they link, and
// can run, before db and the modules only it needs are built); then actor-pack and project-file are absent.
//
// The contract under test: a reader either accepts the input or throws coart::Error; anything else (a crash, a
// sanitizer report, another exception type) is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace coart::fuzz {

/// The targets, by the names `make fuzz` and tests/data/fuzz use: "session-manifest", "template-json",
/// "character-folder", "character-pack", "actor-pack", "curves-csv", "truth-csv", "osc-mapping", "project-file",
/// "layered-art", "layered-psd".
const std::vector<std::string>& targetNames();

/// True for the targets whose input is a zip (the structure-aware mutator applies to them).
bool isZipTarget(const std::string& target);

/// Writes the input where the target's reader expects a user's file (a scratch folder of this process, removed at
/// exit) and runs the reader on it, then uses what it read as the program would (an actor pack is imported into a
/// fresh project; a project file has every stored entity loaded). Throws coart::Error for a refused input; any
/// other exception escapes. Throws std::invalid_argument for an unknown target.
void readInput(const std::string& target, const std::uint8_t* data, std::size_t size);

/// The file readInput writes the input of `target` to (what a refusal's message names).
std::filesystem::path inputPath(const std::string& target);

} // namespace coart::fuzz
