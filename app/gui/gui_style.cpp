#include "app/gui/gui_style.hpp"

#include <filesystem>

namespace cellsim::app::gui {
namespace {

constexpr float kNormalPx = 18.0f;  // readable from the middle of a classroom at 1280 x 800
constexpr float kLargePx = 26.0f;   // from the back row
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

ImVec4 rgb(int r, int g, int b, float a = 1.0f) { return ImVec4(r / 255.0f, g / 255.0f, b / 255.0f, a); }

// Latin-1, Greek (Π, Ψ, µ), punctuation (– …), super/subscripts (⁻¹ ₑ), arrows, maths (− ≈ ≤), shapes (● ■).
const ImWchar kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2070, 0x209F,
                                0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};

}  // namespace

const ImWchar* uiGlyphRanges() { return kGlyphRanges; }

float fontPixels(bool large_font) { return large_font ? kLargePx : kNormalPx; }

Fonts loadFonts() {
    ImGuiIO& io = ImGui::GetIO();
    Fonts fonts;
    std::error_code ec;
    if (std::filesystem::exists(kFontPath, ec)) {
        ImFontConfig config;
        config.OversampleH = 2;  // crisper glyphs on llvmpipe's nearest sampling
        fonts.normal = io.Fonts->AddFontFromFileTTF(kFontPath, kNormalPx, &config, kGlyphRanges);
        fonts.large = io.Fonts->AddFontFromFileTTF(kFontPath, kLargePx, &config, kGlyphRanges);
    }
    fonts.from_dejavu = fonts.normal && fonts.large;
    if (!fonts.from_dejavu) {  // ImGui's 13 px font, scaled up in applyStyle (blurry, but legible)
        ImFontConfig config;
        config.SizePixels = kNormalPx;
        fonts.normal = fonts.large = io.Fonts->AddFontDefault(&config);
    }
    return fonts;
}

void applyStyle(const Fonts& fonts, bool large_font) {
    ImGuiIO& io = ImGui::GetIO();
    io.FontDefault = large_font ? fonts.large : fonts.normal;
    io.FontGlobalScale = fonts.from_dejavu ? 1.0f : fontPixels(large_font) / kNormalPx;

    ImGuiStyle style;  // fresh, so toggling the mode never compounds the scaling
    ImGui::StyleColorsLight(&style);
    style.WindowRounding = 0.0f;
    style.WindowBorderSize = 0.0f;
    style.FrameBorderSize = 1.0f;
    style.FrameRounding = 3.0f;
    style.GrabMinSize = 14.0f;
    style.ItemSpacing = ImVec2(8.0f, 6.0f);
    style.FramePadding = ImVec2(6.0f, 4.0f);
    style.WindowPadding = ImVec2(10.0f, 8.0f);
    ImVec4* c = style.Colors;
    c[ImGuiCol_Text] = rgb(0, 0, 0);
    c[ImGuiCol_TextDisabled] = rgb(95, 95, 95);
    c[ImGuiCol_WindowBg] = rgb(kPanelRgb[0], kPanelRgb[1], kPanelRgb[2]);
    c[ImGuiCol_ChildBg] = rgb(kPanelRgb[0], kPanelRgb[1], kPanelRgb[2]);
    c[ImGuiCol_PopupBg] = rgb(248, 249, 252);
    c[ImGuiCol_MenuBarBg] = rgb(196, 206, 222);
    c[ImGuiCol_Border] = rgb(120, 130, 150);
    c[ImGuiCol_FrameBg] = rgb(255, 255, 255);
    c[ImGuiCol_FrameBgHovered] = rgb(235, 242, 252);
    c[ImGuiCol_FrameBgActive] = rgb(215, 230, 250);
    c[ImGuiCol_Button] = rgb(178, 200, 232);
    c[ImGuiCol_ButtonHovered] = rgb(150, 182, 228);
    c[ImGuiCol_ButtonActive] = rgb(115, 155, 215);
    c[ImGuiCol_SliderGrab] = rgb(30, 85, 170);
    c[ImGuiCol_SliderGrabActive] = rgb(10, 60, 140);
    c[ImGuiCol_CheckMark] = rgb(10, 60, 140);
    c[ImGuiCol_Header] = rgb(178, 200, 232);
    c[ImGuiCol_HeaderHovered] = rgb(150, 182, 228);
    c[ImGuiCol_HeaderActive] = rgb(115, 155, 215);
    c[ImGuiCol_Separator] = rgb(150, 160, 178);
    c[ImGuiCol_PlotLines] = rgb(0, 90, 180);
    style.ScaleAllSizes(fontPixels(large_font) / kNormalPx);
    ImGui::GetStyle() = style;
}

void hoverTooltip(const char* text, float width_em) {
    if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * width_em);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

}  // namespace cellsim::app::gui
