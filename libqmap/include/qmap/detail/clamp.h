// Not part of the API: x clamped to [0, 1], NaN to 0. Every table lookup
// clamps its I so, and every coverage its value.
#pragma once

namespace qmap::detail {

inline double clamp01(double x) { return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; }

}  // namespace qmap::detail
