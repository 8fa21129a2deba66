#pragma once
// glTF's strip, fan and loop modes as plain lists (glTF 2.0, 3.7.2.1), so the renderer and the
// counts see three layouts only: points, line segments, triangles. Each function takes the
// primitive's element order (its indices, or 0..n-1 without them) and returns the list's
// indices in the order the specification numbers the segments or triangles:
//
//   LINE_STRIP      segment i = {v_i, v_i+1}                      i = 0 .. n-2
//   LINE_LOOP       the same, plus the closing {v_n-1, v_0}       (n >= 2)
//   TRIANGLE_STRIP  triangle i = {v_i, v_i+(1+i%2), v_i+(2-i%2)}  i = 0 .. n-3
//   TRIANGLE_FAN    triangle i = {v_i+1, v_i+2, v_0}              i = 0 .. n-3
//
// The strip's odd triangles swap their last two vertices, so every triangle keeps the winding
// (front face) of the first one. Too few elements for one segment or triangle give an empty list.

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra {

[[nodiscard]] std::vector<uint32_t> lineStripToList(std::span<const uint32_t> order);
[[nodiscard]] std::vector<uint32_t> lineLoopToList(std::span<const uint32_t> order);
[[nodiscard]] std::vector<uint32_t> triangleStripToList(std::span<const uint32_t> order);
[[nodiscard]] std::vector<uint32_t> triangleFanToList(std::span<const uint32_t> order);

} // namespace penumbra
