// Number and vector formatting for messages and toString().
#pragma once

#include <qmap/vec.h>

#include <string>

namespace qmap::detail {

std::string number(double v);         // shortest text that reads back as v: "-1", "0.3", "200", "nan"
std::string vec(const Vec3& v);       // "<1, 2, 3>"
std::string mat(const Mat4& m);       // rows: "[[a, b, c, d], ...]"

}  // namespace qmap::detail
