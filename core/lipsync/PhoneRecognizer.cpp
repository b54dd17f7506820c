#include "core/lipsync/PhoneRecognizer.h"

#include "core/Error.h"
#include "core/lipsync/PhoneticRecognizer.h"
#include "core/lipsync/PocketSphinxRecognizer.h"

namespace coart {

std::unique_ptr<PhoneRecognizer> makePhoneRecognizer(std::string_view name)
{
    if (name == "pocketsphinx")
        return std::make_unique<PocketSphinxRecognizer>();
    if (name == "phonetic")
        return std::make_unique<PhoneticRecognizer>();
    throw Error("unknown recogniser \"" + std::string(name) + "\" (pocketsphinx or phonetic)");
}

} // namespace coart
