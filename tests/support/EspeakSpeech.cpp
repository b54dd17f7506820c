#include "tests/support/EspeakSpeech.h"

#include "core/Error.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

namespace coart::test {

namespace {

struct Capture {
    std::vector<int16_t> pcm;
    std::vector<std::pair<int, std::string>> events; // ms, eSpeak phoneme name
};

Capture* capture = nullptr; // espeak-ng's callback has no user pointer that survives synchronous mode

int onSynth(short* wav, int samples, espeak_EVENT* events)
{
    if (wav && samples > 0)
        capture->pcm.insert(capture->pcm.end(), wav, wav + samples);
    for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e)
        if (e->type == espeakEVENT_PHONEME)
            capture->events.emplace_back(e->audio_position,
                                         std::string(e->id.string, strnlen(e->id.string, sizeof e->id.string)));
    return 0;
}

void put32(std::ofstream& out, uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); }
void put16(std::ofstream& out, uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); }

void writeWav(const std::filesystem::path& path, const std::vector<int16_t>& pcm, int rate)
{
    std::ofstream out(path, std::ios::binary);
    const auto bytes = static_cast<uint32_t>(pcm.size() * 2);
    out.write("RIFF", 4);
    put32(out, 36 + bytes);
    out.write("WAVEfmt ", 8);
    put32(out, 16);
    put16(out, 1); // PCM
    put16(out, 1); // mono
    put32(out, static_cast<uint32_t>(rate));
    put32(out, static_cast<uint32_t>(rate) * 2);
    put16(out, 2);
    put16(out, 16);
    out.write("data", 4);
    put32(out, bytes);
    out.write(reinterpret_cast<const char*>(pcm.data()), bytes);
    if (!out)
        throw Error(path.string() + ": cannot write the synthetic speech");
}

} // namespace

std::string arpabetOfEspeak(const std::string& name)
{
    // eSpeak's US-English phoneme names (espeak-ng's phsource/ph_english, ph_english_us).
    static const std::map<std::string, std::string> table{
        {"p", "P"},    {"b", "B"},    {"m", "M"},    {"t", "T"},    {"d", "D"},    {"k", "K"},    {"g", "G"},
        {"f", "F"},    {"v", "V"},    {"T", "TH"},   {"D", "DH"},   {"s", "S"},    {"z", "Z"},    {"S", "SH"},
        {"Z", "ZH"},   {"tS", "CH"},  {"dZ", "JH"},  {"h", "HH"},   {"n", "N"},    {"N", "NG"},   {"l", "L"},
        {"r", "R"},    {"w", "W"},    {"j", "Y"},    {"t#", "T"},   {"d#", "D"},   {"n-", "N"},   {"@L", "L"},
        {"l/", "L"},   {"r-", "R"},   {"?", "SIL"},  {"a", "AE"},   {"aa", "AE"},  {"a#", "AH"},  {"A:", "AA"},
        {"A@", "AA"},  {"0", "AA"},   {"O:", "AO"},  {"O", "AO"},   {"O@", "AO"},  {"o@", "AO"},  {"@", "AH"},
        {"@2", "AH"},  {"@5", "AH"},  {"3", "ER"},   {"3:", "ER"},  {"VR", "ER"},  {"E", "EH"},   {"e@", "EH"},
        {"I", "IH"},   {"I2", "IH"},  {"I#", "IH"},  {"i", "IY"},   {"i:", "IY"},  {"i@", "IY"},  {"I@", "IY"},
        {"U", "UH"},   {"U@", "UH"},  {"u:", "UW"},  {"V", "AH"},   {"aI", "AY"},  {"aI@", "AY"}, {"aU", "AW"},
        {"aU@", "AW"}, {"eI", "EY"},  {"OI", "OY"},  {"oU", "OW"},  {"@U", "OW"},  {"_", "SIL"},  {"_:", "SIL"},
        {"_!", "SIL"}, {"_|", "SIL"}, {"||", "SIL"}, {"O2", "AO"},  {"i@3", "IY"}, {"aI3", "AY"}, {"@3", "ER"},
        {"3r", "ER"},  {"oUl", "OW"}, {"aI2", "AY"}, {"e", "EH"},   {"o", "OW"},   {"u", "UW"},   {"A", "AA"},
    };
    const auto it = table.find(name);
    return it == table.end() ? std::string() : it->second;
}

Speech speakToWav(const std::string& text, const std::filesystem::path& wav, int wordsPerMinute,
                  double leadingSilence)
{
    static const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_PHONEME_EVENTS);
    if (rate <= 0 || espeak_SetVoiceByName("en-us") != EE_OK)
        throw Error("espeak-ng cannot start (is espeak-ng-data installed?)");
    Capture c;
    capture = &c;
    espeak_SetSynthCallback(onSynth);
    espeak_SetParameter(espeakRATE, wordsPerMinute, 0);
    const auto lead = static_cast<size_t>(leadingSilence * rate);
    c.pcm.assign(lead, 0);
    espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
    espeak_Synchronize();
    capture = nullptr;
    writeWav(wav, c.pcm, rate);
    Speech s;
    s.sampleRate = rate;
    s.duration = static_cast<double>(c.pcm.size()) / rate;
    for (const auto& [ms, name] : c.events) {
        std::string phone = arpabetOfEspeak(name);
        if (phone.empty() && std::none_of(name.begin(), name.end(), [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)); }))
            continue; // a modifier (";" palatalised): the phoneme before it goes on
        if (phone.empty())
            throw Error("espeak-ng phoneme \"" + name + "\" has no ARPAbet name in arpabetOfEspeak");
        const double start = leadingSilence + ms / 1000.0;
        if (!s.phones.empty())
            s.phones.back().end = start;
        s.phones.push_back({start, s.duration, phone});
    }
    std::erase_if(s.phones, [](const TimedPhone& p) { return p.end <= p.start; });
    return s;
}

} // namespace coart::test
