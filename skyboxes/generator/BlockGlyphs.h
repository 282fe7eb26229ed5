// A tiny 5x7 block font for the orientation pattern's labels.
#pragma once

#include <glm/vec2.hpp>

#include <string>

namespace rt::skygen {

// How a point relates to a line of block glyphs.
enum class Ink { None, Outline, Fill };

// Lays `text` out centred on the origin, `cell` units per glyph block, x to the
// right and y up as the reader sees it, one empty block between glyphs. Fill inside a
// block, Outline within `outline` units of one (a dark rim keeps the label legible on
// any background). Knows + - X Y Z; any other character is blank.
Ink blockTextInk(const std::string &text, const glm::dvec2 &p, double cell, double outline);

} // namespace rt::skygen
