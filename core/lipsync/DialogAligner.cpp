#include "core/lipsync/DialogAligner.h"

#include "core/Error.h"
#include "core/io/TextFile.h"
#include "core/lipsync/PhoneShapes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

namespace coart {

namespace {

std::vector<std::string> wordsOf(std::string_view text)
{
    std::vector<std::string> out;
    std::string word;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalpha(c) || (c == '\'' && !word.empty()))
            word += static_cast<char>(std::tolower(c));
        else if (!word.empty())
            out.push_back(std::exchange(word, {}));
    }
    if (!word.empty())
        out.push_back(word);
    return out;
}

bool isClosure(const std::string& phone) { return phone == "M" || phone == "B" || phone == "P"; }

constexpr double kClosure = 0.06; // s of a closure put back: the shortest M/B/P espeak-ng and people make

// The centre of the quietest `length` s within [from, to] (the middle when no frame lies there).
double quietest(const std::vector<SpeechFrame>& frames, double from, double to, double length)
{
    double best = (from + to) / 2, bestDb = 1e9;
    const auto first = std::lower_bound(frames.begin(), frames.end(), from + length / 2,
                                        [](const SpeechFrame& f, double t) { return f.time < t; });
    const auto span = static_cast<std::ptrdiff_t>(std::lround(length / kSpeechFrameStep));
    for (auto it = first; it != frames.end() && it->time <= to - length / 2; ++it) {
        const auto begin = it - std::min(span / 2, it - frames.begin());
        const auto end = std::min(frames.end(), begin + span);
        double db = 0;
        for (auto f = begin; f != end; ++f)
            db += f->energyDb;
        db /= static_cast<double>(std::max<std::ptrdiff_t>(1, end - begin));
        if (db < bestDb) {
            bestDb = db;
            best = it->time;
        }
    }
    return best;
}

// `phone` over [centre - length/2, centre + length/2] in the sorted `track`: the phones it overlaps give way.
void insertPhone(PhoneTrack& track, double centre, double length, const std::string& phone)
{
    const double from = std::max(0.0, centre - length / 2), to = centre + length / 2;
    PhoneTrack out;
    for (const TimedPhone& p : track) {
        if (p.end <= from || p.start >= to) {
            out.push_back(p);
            continue;
        }
        if (p.start < from)
            out.push_back({p.start, from, p.phone});
        if (p.end > to)
            out.push_back({to, p.end, p.phone});
    }
    out.push_back({from, to, phone});
    std::sort(out.begin(), out.end(), [](const TimedPhone& a, const TimedPhone& b) { return a.start < b.start; });
    track = std::move(out);
}

// Edit costs: a same-shape substitution is nearly free (the mouth does not care), another one costs as much as a
// gap, so the alignment follows the mouth's gestures.
double substitution(const std::string& heard, const std::string& said)
{
    if (heard == said)
        return 0;
    return shapesOfPhone(heard).first == shapesOfPhone(said).first ? 0.4 : 1.2;
}

} // namespace

DialogAligner::DialogAligner(const std::filesystem::path& dictionary)
{
    std::istringstream in(readTextFile(dictionary, "pronouncing dictionary"));
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string word, phone;
        if (!(fields >> word) || word.find('(') != std::string::npos)
            continue;
        std::vector<std::string> phones;
        while (fields >> phone && phone[0] != '#')
            phones.push_back(phone);
        if (!phones.empty())
            words_.emplace(word, std::move(phones));
    }
    if (words_.empty())
        throw Error(dictionary.string() + ": no words in this pronouncing dictionary");
}

std::vector<std::string> DialogAligner::phonemesOf(std::string_view text) const
{
    std::vector<std::string> out;
    for (const std::string& w : wordsOf(text))
        if (const auto it = words_.find(w); it != words_.end())
            out.insert(out.end(), it->second.begin(), it->second.end());
    return out;
}

std::vector<std::string> DialogAligner::unknownWords(std::string_view text) const
{
    std::vector<std::string> out;
    for (const std::string& w : wordsOf(text))
        if (!words_.contains(w))
            out.push_back(w);
    return out;
}

PhoneTrack DialogAligner::align(const PhoneTrack& recognised, std::string_view text,
                                const std::vector<SpeechFrame>& frames) const
{
    const std::vector<std::string> said = phonemesOf(text);
    const size_t n = recognised.size(), m = said.size();
    if (n == 0 || m == 0)
        return recognised;
    // cost[i][j]: the first i heard against the first j said.
    std::vector<double> cost((n + 1) * (m + 1));
    const auto at = [&](size_t i, size_t j) -> double& { return cost[i * (m + 1) + j]; };
    for (size_t i = 0; i <= n; ++i)
        at(i, 0) = static_cast<double>(i);
    for (size_t j = 0; j <= m; ++j)
        at(0, j) = static_cast<double>(j);
    for (size_t i = 1; i <= n; ++i)
        for (size_t j = 1; j <= m; ++j)
            at(i, j) = std::min({at(i - 1, j - 1) + substitution(recognised[i - 1].phone, said[j - 1]),
                                 at(i - 1, j) + 1, at(i, j - 1) + 1});
    // The alignment's steps, back from the end: heard index (or n: none) and said index (or m: none).
    std::vector<std::pair<size_t, size_t>> steps;
    for (size_t i = n, j = m; i > 0 || j > 0;) {
        if (i > 0 && j > 0 && at(i, j) == at(i - 1, j - 1) + substitution(recognised[i - 1].phone, said[j - 1]))
            steps.emplace_back(--i, --j);
        else if (i > 0 && at(i, j) == at(i - 1, j) + 1)
            steps.emplace_back(--i, m); // heard, not in the text: kept as heard
        else
            steps.emplace_back(n, --j); // said, not heard
    }
    std::reverse(steps.begin(), steps.end());
    // Relabel the pairs, keep what was heard only; a closure said but not heard is put back afterwards, in the
    // quietest 60 ms between the phones heard around it (a stop's closure is silence; a nasal is quieter than the
    // vowels around it).
    PhoneTrack out;
    std::vector<std::pair<double, double>> windows; // where each missed closure may go
    std::vector<std::string> missed;
    double lastEnd = recognised.front().start;
    for (size_t k = 0; k < steps.size(); ++k) {
        const auto [i, j] = steps[k];
        if (i < n) {
            TimedPhone p = recognised[i];
            if (j < m)
                p.phone = said[j];
            lastEnd = p.end;
            out.push_back(std::move(p));
        } else if (isClosure(said[j])) {
            double nextStart = recognised.back().end;
            for (size_t l = k + 1; l < steps.size(); ++l)
                if (steps[l].first < n) {
                    nextStart = recognised[steps[l].first].start;
                    break;
                }
            windows.emplace_back(std::min(lastEnd, nextStart) - 0.1, std::max(lastEnd, nextStart) + 0.1);
            missed.push_back(said[j]);
        }
    }
    for (size_t k = 0; k < missed.size(); ++k)
        insertPhone(out, quietest(frames, windows[k].first, windows[k].second, kClosure), kClosure, missed[k]);
    return out;
}

} // namespace coart
