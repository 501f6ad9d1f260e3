#include "core/image/image_labels.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace cornrow::core {

namespace {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

// One row per string, '#' set.
using Glyph = std::array<std::string_view, kGlyphHeight>;

const Glyph* glyphOf(char letter)
{
    static constexpr Glyph a{".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"};
    static constexpr Glyph i{"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "#####"};
    static constexpr Glyph l{"#....", "#....", "#....", "#....", "#....", "#....", "#####"};
    static constexpr Glyph p{"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."};
    static constexpr Glyph r{"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"};
    static constexpr Glyph s{".####", "#....", "#....", ".###.", "....#", "....#", "####."};
    switch (letter) {
    case 'A': return &a;
    case 'I': return &i;
    case 'L': return &l;
    case 'P': return &p;
    case 'R': return &r;
    case 'S': return &s;
    default: return nullptr;
    }
}

// The text's cells (font pixels), one column of space between letters.
glm::ivec2 cellsOf(std::string_view text)
{
    return {text.empty() ? 0 : static_cast<int>(text.size()) * (kGlyphWidth + 1) - 1, kGlyphHeight};
}

void setPixel(Image& image, int x, int y, glm::vec4 colour)
{
    if (x >= 0 && y >= 0 && x < image.width() && y < image.height())
        image.at(x, y) = colour;
}

// Draws `text` with its top-left cell at (x, y), each cell `scale` pixels square; the outline
// first, one pixel around every set cell, then the letters.
void drawText(Image& image, std::string_view text, int x, int y, int scale)
{
    for (const bool outline : {true, false}) {
        for (std::size_t n = 0; n < text.size(); ++n) {
            const Glyph* glyph = glyphOf(text[n]);
            if (!glyph)
                continue;
            const int left = x + static_cast<int>(n) * (kGlyphWidth + 1) * scale;
            for (int row = 0; row < kGlyphHeight; ++row)
                for (int column = 0; column < kGlyphWidth; ++column) {
                    if ((*glyph)[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] != '#')
                        continue;
                    const int margin = outline ? 1 : 0;
                    for (int py = -margin; py < scale + margin; ++py)
                        for (int px = -margin; px < scale + margin; ++px)
                            setPixel(image, left + column * scale + px, y + row * scale + py,
                                     outline ? glm::vec4(0, 0, 0, 1) : glm::vec4(1));
                }
        }
    }
}

}  // namespace

void drawEdgeLabels(Image& image, const EdgeLabels& labels)
{
    const int scale = std::max(1, std::min(image.width(), image.height()) / 100);
    const int margin = 2 * scale;
    const auto place = [&](const std::string& text, double fx, double fy) {
        const glm::ivec2 size = cellsOf(text) * scale;
        // fx, fy: 0 at the left/top edge, 0.5 centred, 1 at the right/bottom edge.
        const int x = static_cast<int>(margin + fx * (image.width() - size.x - 2 * margin));
        const int y = static_cast<int>(margin + fy * (image.height() - size.y - 2 * margin));
        drawText(image, text, x, y, scale);
    };
    place(labels.left, 0.0, 0.5);
    place(labels.right, 1.0, 0.5);
    place(labels.top, 0.5, 0.0);
    place(labels.bottom, 0.5, 1.0);
}

}  // namespace cornrow::core
