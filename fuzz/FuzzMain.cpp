// One libFuzzer target: COART_FUZZ_TARGET names the reader (fuzz/FuzzReaders.h); built once per target by
// fuzz/CMakeLists.txt. A refused input is a coart::Error and fine; any other exception escapes, and libFuzzer
// reports the abort (std::terminate) as a crash along with every sanitizer report.
#include "core/Error.h"
#include "fuzz/FuzzReaders.h"
#include "fuzz/ZipMutator.h"

#include <cstddef>
#include <cstdint>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try {
        coart::fuzz::readInput(COART_FUZZ_TARGET, data, size);
    } catch (const coart::Error&) {
        // refused with a message: what a hostile input should get
    }
    return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed)
{
    if (!coart::fuzz::isZipTarget(COART_FUZZ_TARGET))
        return LLVMFuzzerMutate(data, size, maxSize);
    return coart::fuzz::mutateZip(data, size, maxSize, seed, LLVMFuzzerMutate);
}
