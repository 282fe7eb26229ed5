#include "generator/BlockGlyphs.h"

#include <array>
#include <cmath>

namespace rt::skygen {

namespace {

constexpr int glyphWidth = 5;
constexpr int glyphHeight = 7;
using GlyphRows = std::array<const char *, glyphHeight>; // top row first, '#' is a block

const GlyphRows *glyphFor(char c)
{
    static const GlyphRows plus = {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."};
    static const GlyphRows minus = {".....", ".....", ".....", "#####", ".....", ".....", "....."};
    static const GlyphRows x = {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"};
    static const GlyphRows y = {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."};
    static const GlyphRows z = {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"};
    switch (c) {
    case '+':
        return &plus;
    case '-':
        return &minus;
    case 'X':
        return &x;
    case 'Y':
        return &y;
    case 'Z':
        return &z;
    default:
        return nullptr;
    }
}

// Whether block (column, row) of the laid-out text is set; row 0 is the top row.
bool blockSet(const std::string &text, int column, int row)
{
    if (row < 0 || row >= glyphHeight || column < 0)
        return false;
    const int pitch = glyphWidth + 1;
    const std::size_t glyph = static_cast<std::size_t>(column / pitch);
    const int inGlyph = column % pitch;
    if (glyph >= text.size() || inGlyph >= glyphWidth)
        return false;
    const GlyphRows *rows = glyphFor(text[glyph]);
    return rows && (*rows)[row][inGlyph] == '#';
}

} // namespace

Ink blockTextInk(const std::string &text, const glm::dvec2 &p, double cell, double outline)
{
    const int columns = static_cast<int>(text.size()) * (glyphWidth + 1) - 1;
    // Block coordinates: column from the text's left edge, row from its top edge.
    const double bx = p.x / cell + columns / 2.0;
    const double by = glyphHeight / 2.0 - p.y / cell;
    if (blockSet(text, static_cast<int>(std::floor(bx)), static_cast<int>(std::floor(by))))
        return Ink::Fill;
    // The outline: any set block whose square, grown by `outline`, holds p.
    const double grow = outline / cell;
    for (int row = static_cast<int>(std::floor(by - grow)); row <= static_cast<int>(std::floor(by + grow)); ++row) {
        for (int column = static_cast<int>(std::floor(bx - grow)); column <= static_cast<int>(std::floor(bx + grow));
             ++column) {
            if (blockSet(text, column, row))
                return Ink::Outline;
        }
    }
    return Ink::None;
}

} // namespace rt::skygen
