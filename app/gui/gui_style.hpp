#pragma once
// Look of the app for a classroom projector: a light theme next to the light cell picture, black text,
// DejaVu Sans at 18 px (26 px in large-font mode) with Greek letters and sub/superscripts for Π, Ψₑ, m⁻¹.
#include <imgui.h>

namespace cellsim::app::gui {

// Panel background, opaque. The screenshot test looks for this exact colour.
constexpr unsigned char kPanelRgb[3] = {222, 228, 238};

// Semantic colours (RGBA as ImU32 via IM_COL32).
constexpr ImU32 kHealthyColour = IM_COL32(20, 140, 50, 255);
constexpr ImU32 kFailedColour = IM_COL32(200, 0, 0, 255);
constexpr ImU32 kNoteColour = IM_COL32(160, 70, 0, 255);     // clamp notes and warnings, dark orange
constexpr ImU32 kPlotLineColour = IM_COL32(0, 90, 180, 255);
constexpr ImU32 kPlotGridColour = IM_COL32(200, 205, 215, 255);

struct Fonts {
    ImFont* normal = nullptr;
    ImFont* large = nullptr;
    bool from_dejavu = false;  // false: ImGui's built-in font, scaled (DejaVu was not found)
};

// The codepoint ranges the fonts are built with (pairs, zero-terminated, as ImGui takes them).
const ImWchar* uiGlyphRanges();

// Adds both fonts to the atlas; call once after ImGui::CreateContext and before the first frame.
Fonts loadFonts();
// Colours, sizes and the default font for the mode; call between frames (before ImGui::NewFrame).
void applyStyle(const Fonts& fonts, bool large_font);
// Pixels of one text line in the current mode, for layout (18 or 26).
float fontPixels(bool large_font);

// The hovered item's tooltip (also over disabled items, to say why they are off), wrapped at width_em
// font sizes.
void hoverTooltip(const char* text, float width_em = 28.0f);

}  // namespace cellsim::app::gui
