// Scene-mutation fuzz test of the command line: every shipped scene, mutated (values swapped for 0, -1, 1e-300,
// 1e300, NaN, inf, scaled by powers of ten, or set to an end of the key's documented range; lines deleted,
// repeated or swapped; bytes changed; the file cut),
// each run as `cellsim run --scene MUTANT --until 2e-8 --out DIR` by the real binary. Asserted for each: no
// signal, no hang past the bound, an exit status of 0, 2 or 3; exit 2 writes nothing (DIR does not exist);
// exit 0 and 3 write no NaN or infinity (timeseries.csv, stages.csv, summary.json). A finding is kept as a
// scene file in the scratch folder and named on stderr.
//   scene_mutation_fuzz [MUTATIONS_PER_SCENE [SEED]]
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/scene/scene.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;
using cellsim::test::Outcome;

namespace {

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    for (char c : text) {
        if (c == '\n') {
            lines.push_back(line);
            line.clear();
        } else {
            line += c;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
}

// The spec of `key` in the table whose header ([table]) is the last one above line `at`; null if none.
const cellsim::ParamSpec* specAbove(const std::vector<std::string>& lines, std::size_t at, const std::string& key) {
    for (std::size_t i = at + 1; i-- > 0;) {
        const std::string& l = lines[i];
        if (l.size() < 3 || l[0] != '[' || l[1] == '[') continue;
        const std::string table = l.substr(1, l.find(']') - 1);
        const std::vector<cellsim::ParamSpec>* specs = nullptr;
        for (const auto& [name, s] : cellsim::coreTables())
            if (name == table) specs = s;
        if (const cellsim::EffectInfo* e = cellsim::findEffect(table)) specs = &e->params;
        if (!specs) return nullptr;
        for (const auto& s : *specs)
            if (s.key == key) return &s;
        return nullptr;
    }
    return nullptr;
}

// One mutation of a scene file's text.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
    std::vector<std::string> lines = splitLines(text);
    if (lines.empty()) return text;
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    static const std::regex number(R"(=\s*([-+]?[0-9][0-9_.eE+-]*))");
    static const char* values[] = {"0", "-1", "1e-300", "1e300", "nan", "inf", "-inf", "1e6", "2147483648",
                                   "-0.0", "1e-14", "1", "0.5", "99999999999", "-1e-300"};
    switch (pick(9)) {
    case 7:
    case 8: {  // a value set to an end of its documented range: inside the range, so it must run or be refused
        std::vector<std::size_t> with_numbers;
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i].find('#') != 0 && std::regex_search(lines[i], number)) with_numbers.push_back(i);
        if (with_numbers.empty()) break;
        const std::size_t i = with_numbers[pick(with_numbers.size())];
        std::string& l = lines[i];
        const std::string key = l.substr(0, l.find_first_of(" =\t"));
        const cellsim::ParamSpec* spec = specAbove(lines, i, key);
        if (!spec || (spec->type != cellsim::ParamType::Real && spec->type != cellsim::ParamType::Integer)) break;
        std::smatch m;
        std::regex_search(l, m, number);
        char buf[64];
        const double v = pick(2) == 0 ? spec->min : spec->max;
        if (spec->type == cellsim::ParamType::Integer) std::snprintf(buf, sizeof buf, "%.0f", v);
        else std::snprintf(buf, sizeof buf, "%.17g", v);
        std::string text = buf;
        if (spec->type == cellsim::ParamType::Real && text.find_first_of(".e") == std::string::npos) text += ".0";
        l = l.substr(0, static_cast<std::size_t>(m.position(1))) + text + l.substr(static_cast<std::size_t>(m.position(1) + m.length(1)));
        break;
    }
    case 0:
    case 1: {  // a value replaced (twice as likely: values are what users edit)
        std::vector<std::size_t> with_numbers;
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i].find('#') != 0 && std::regex_search(lines[i], number)) with_numbers.push_back(i);
        if (with_numbers.empty()) break;
        std::string& l = lines[with_numbers[pick(with_numbers.size())]];
        std::smatch m;
        std::regex_search(l, m, number);
        std::string v;
        if (pick(2) == 0) {
            v = values[pick(sizeof values / sizeof *values)];
        } else {  // the value scaled by 10^k, k in [-8, 8]
            const double x = std::strtod(m[1].str().c_str(), nullptr);
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.6g", x * std::pow(10.0, static_cast<int>(pick(17)) - 8));
            v = buf;
            if (v.find_first_of(".en") == std::string::npos) v += ".0";
        }
        l = l.substr(0, static_cast<std::size_t>(m.position(1))) + v + l.substr(static_cast<std::size_t>(m.position(1) + m.length(1)));
        break;
    }
    case 2: lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size()))); break;
    case 3: {
        const std::size_t i = pick(lines.size());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())), lines[i]);
        break;
    }
    case 4: std::swap(lines[pick(lines.size())], lines[pick(lines.size())]); break;
    case 5: {
        std::string& l = lines[pick(lines.size())];
        if (!l.empty()) l[pick(l.size())] = static_cast<char>(32 + pick(95));
        break;
    }
    case 6: {
        std::string s = joinLines(lines);
        return s.substr(0, pick(s.size() + 1));
    }
    }
    return joinLines(lines);
}

bool hasNonFinite(const std::string& text) {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    return lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
    const int per_scene = argc > 1 ? std::atoi(argv[1]) : 12;
    const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20261221ull;
    const double bound_s = 60;  // a mutant's run of 2e-8 s (a few steps) takes well under a second
    std::vector<fs::path> scenes;
    for (const auto& e : fs::recursive_directory_iterator(CELLSIM_SCENE_DIR))
        if (e.path().extension() == ".toml") scenes.push_back(e.path());
    std::sort(scenes.begin(), scenes.end());
    const fs::path dir = fs::temp_directory_path() / ("cellsim_scene_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::mt19937_64 rng(seed);
    int findings = 0, runs = 0, counts[4] = {0, 0, 0, 0};
    for (const auto& scene : scenes) {
        const std::string original = cellsim::test::readFile(scene);
        for (int k = 0; k < per_scene; ++k) {
            std::string text = mutate(original, rng);
            if (rng() % 3 == 0) text = mutate(text, rng);  // some get two
            const fs::path file = dir / "mutant.toml", out = dir / "out";
            fs::remove_all(out);
            std::ofstream(file, std::ios::binary) << text;
            const Outcome o = cellsim::test::runCellsim({"run", "--scene", file.string(), "--until", "2e-8", "--out", out.string()}, bound_s);
            ++runs;
            std::string problem;
            if (!o.started) problem = "the binary did not start";
            else if (o.timed_out) problem = "no exit within the bound";
            else if (o.signal) problem = "killed by signal " + std::to_string(o.signal);
            else if (o.status != 0 && o.status != 2 && o.status != 3) problem = "exit status " + std::to_string(o.status);
            else if (o.status == 2 && fs::exists(out)) problem = "exit 2 but the output folder was written";
            else if (o.status == 0 || o.status == 3) {
                for (const char* f : {"timeseries.csv", "stages.csv", "summary.json"}) {
                    if (!fs::exists(out / f)) problem = std::string("exit ") + std::to_string(o.status) + " without " + f;
                    else if (hasNonFinite(cellsim::test::readFile(out / f))) problem = std::string("NaN or inf in ") + f;
                }
                if (fs::exists(out / "PARTIAL")) problem = "a finished run left its PARTIAL marker";
            }
            if (o.status >= 0 && o.status <= 3) counts[o.status]++;
            if (!problem.empty()) {
                const fs::path keep = dir / ("finding_" + std::to_string(findings++) + ".toml");
                fs::copy_file(file, keep, fs::copy_options::overwrite_existing);
                std::fprintf(stderr, "FINDING (%s, mutation %d): %s; scene kept as %s\n%s\n", scene.filename().c_str(), k,
                             problem.c_str(), keep.c_str(), o.output.substr(0, 600).c_str());
            }
        }
    }
    std::printf("%d mutated scenes from %zu shipped ones: %d exit 0, %d exit 2, %d exit 3; %d findings\n", runs,
                scenes.size(), counts[0], counts[2], counts[3], findings);
    if (findings == 0) fs::remove_all(dir);
    return findings == 0 ? 0 : 1;
}
