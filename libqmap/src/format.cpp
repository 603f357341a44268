#include "format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace qmap::detail {

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

std::string vec(const Vec3& v) {
    return "<" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ">";
}

std::string mat(const Mat4& m) {
    std::string s = "[";
    for (int row = 0; row < 4; ++row) {
        s += row ? ", [" : "[";
        for (int col = 0; col < 4; ++col) {
            s += (col ? ", " : "") + number(m[col][row]);
        }
        s += "]";
    }
    return s + "]";
}

}  // namespace qmap::detail

namespace qmap {

std::string Colour::toString() const {
    using detail::number;
    return "Colour{" + number(r) + ", " + number(g) + ", " + number(b) + ", a " + number(a) + "}";
}

}  // namespace qmap
