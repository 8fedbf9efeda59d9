// Every character any UI or picture string uses can be drawn: the test walks the string literals of the
// sources (C++ outside comments, TOML values outside comments) and checks each codepoint against the font
// ranges the window builds its atlas from, against the DejaVu font itself, and, for the picture's own
// strings (render/), against the renderer's atlas. A missing glyph is drawn as "?" (as "V̄w" once was).
#include <doctest/doctest.h>
#include <stb/stb_truetype.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/gui/gui_style.hpp"
#include "render/font_atlas.hpp"

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The contents of the "..." literals of C++ source, outside // and /* */ comments and character literals.
std::string cppStringLiterals(const std::string& src) {
    std::string out;
    enum { Code, Line, Block, Str, Chr } state = Code;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const char c = src[i], n = i + 1 < src.size() ? src[i + 1] : '\0';
        switch (state) {
        case Code:
            if (c == '/' && n == '/') state = Line;
            else if (c == '/' && n == '*') state = Block;
            else if (c == '"') state = Str;
            else if (c == '\'') state = Chr;
            break;
        case Line: if (c == '\n') state = Code; break;
        case Block: if (c == '*' && n == '/') { state = Code; ++i; } break;
        case Str:
            if (c == '\\') ++i;
            else if (c == '"') { state = Code; out += '\n'; }
            else out += c;
            break;
        case Chr:
            if (c == '\\') ++i;
            else if (c == '\'') state = Code;
            break;
        }
    }
    return out;
}

// TOML: the text of each line before a '#' that is outside quotes.
std::string tomlValues(const std::string& src) {
    std::string out;
    bool quoted = false, comment = false;
    for (char c : src) {
        if (c == '\n') { quoted = comment = false; out += c; continue; }
        if (comment) continue;
        if (c == '"') quoted = !quoted;
        if (c == '#' && !quoted) { comment = true; continue; }
        out += c;
    }
    return out;
}

std::vector<int> codepoints(const std::string& utf8) {
    std::vector<int> out;
    for (std::size_t i = 0; i < utf8.size();) {
        const unsigned char lead = static_cast<unsigned char>(utf8[i]);
        const int len = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 1;
        int cp = len == 1 ? lead : lead & (0x7F >> len);
        for (int k = 1; k < len && i + k < utf8.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
        out.push_back(cp);
        i += len;
    }
    return out;
}

std::string hexOf(int cp) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", cp);
    return text;
}

std::string utf8Of(int cp) {
    std::string s;
    if (cp < 0x80) s += static_cast<char>(cp);
    else if (cp < 0x800) { s += static_cast<char>(0xC0 | (cp >> 6)); s += static_cast<char>(0x80 | (cp & 0x3F)); }
    else { s += static_cast<char>(0xE0 | (cp >> 12)); s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)); s += static_cast<char>(0x80 | (cp & 0x3F)); }
    return s;
}

bool inUiRanges(int cp) {
    for (const ImWchar* r = cellsim::app::gui::uiGlyphRanges(); r[0]; r += 2)
        if (cp >= r[0] && cp <= r[1]) return true;
    return false;
}

// Non-ASCII codepoints of the string literals of the files under `dir` with extension `ext`, with where seen;
// files under a folder of `skip` (paths relative to the source root) are left out.
std::map<int, std::string> charactersUnder(const fs::path& dir, const std::string& ext,
                                           const std::vector<std::string>& skip = {}) {
    std::map<int, std::string> seen;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.path().extension() != ext) continue;
        const std::string relative = e.path().lexically_relative(CELLSIM_SOURCE_DIR).string();
        if (std::any_of(skip.begin(), skip.end(), [&](const std::string& s) { return relative.rfind(s, 0) == 0; }))
            continue;
        const std::string text = readAll(e.path());
        const std::string strings = ext == ".toml" ? tomlValues(text) : cppStringLiterals(text);
        for (int cp : codepoints(strings))
            if (cp >= 0x80 && !seen.count(cp)) seen[cp] = e.path().lexically_relative(CELLSIM_SOURCE_DIR).string();
    }
    return seen;
}

}  // namespace

TEST_CASE("glyphs: every character of the window's strings is in its font atlas and in the font") {
    const std::string font = readAll("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    REQUIRE_MESSAGE(!font.empty(), "fonts-dejavu-core is not installed");
    stbtt_fontinfo info{};
    const auto* data = reinterpret_cast<const unsigned char*>(font.data());
    REQUIRE(stbtt_InitFont(&info, data, stbtt_GetFontOffsetForIndex(data, 0)));
    // What the window shows: its own strings, the engine's (parameter help in tooltips, notes, errors) and
    // the scenes' (names, descriptions, stage labels).
    std::map<int, std::string> used;
    // engine/study and engine/output write files (Markdown pages, VTK), never text in the window.
    for (const auto& [dir, ext] : {std::pair{"app", ".cpp"}, std::pair{"engine", ".cpp"}, std::pair{"assets/scenes", ".toml"}})
        for (const auto& [cp, where] :
             charactersUnder(fs::path(CELLSIM_SOURCE_DIR) / dir, ext, {"engine/study/", "engine/output/"}))
            used.emplace(cp, where);
    CHECK(used.size() > 10);  // the walk found the Greek letters, units and sub/superscripts
    for (const auto& [cp, where] : used) {
        INFO(hexOf(cp) << " '" << utf8Of(cp) << "' in " << where);
        CHECK(inUiRanges(cp));
        CHECK(stbtt_FindGlyphIndex(&info, cp) != 0);
        // ImGui 1.86 draws one glyph per codepoint: a combining mark (U+0300...036F) would not join its letter.
        CHECK_FALSE((cp >= 0x0300 && cp <= 0x036F));
    }
}

TEST_CASE("glyphs: every character of the picture's strings is in the renderer's atlas") {
    const auto used = charactersUnder(fs::path(CELLSIM_SOURCE_DIR) / "render", ".cpp");
    CHECK(used.size() >= 3);  // µ, ³, ₀ at least
    for (const auto& [cp, where] : used) {
        INFO(hexOf(cp) << " '" << utf8Of(cp) << "' in " << where);
        CHECK(cellsim::render::atlasHasCodepoint(cp));
    }
}
