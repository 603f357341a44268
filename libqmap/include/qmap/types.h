// libqmap basic value types: vectors, matrices, premultiplied colours,
// affine transforms, and the Porter-Duff operators (Fig. 12).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <stdexcept>
#include <string>

namespace qmap {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

// A colour that is not premultiplied (light, pigment).
struct Rgb {
    double r = 0.0, g = 0.0, b = 0.0;
};

// A premultiplied Porter-Duff colour C = alpha (r, g, b, 1): rgb already
// multiplied by a. Make one from a straight colour with premultiply().
struct Colour {
    double r = 0.0, g = 0.0, b = 0.0, a = 0.0;
    std::string toString() const;
};
inline bool operator==(const Colour& x, const Colour& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
}
inline Colour premultiply(const Rgb& c, double alpha) {
    return Colour{c.r * alpha, c.g * alpha, c.b * alpha, alpha};
}

// One colour_map entry: a straight (not premultiplied) colour with opacity
// alpha = 1 - filter - transmit, at intensity `value`.
struct ColourMapEntry {
    double value = 0.0;
    Rgb rgb;
    double alpha = 1.0;
};

// The operator jump table (contract table; qmap.inc names QM_*).
enum class Op : int {
    Clear = 0, AAlone = 1, BAlone = 2, AOverB = 3, BOverA = 4, AInB = 5, BInA = 6,
    AOutB = 7, BOutA = 8, AAtopB = 9, BAtopA = 10, AXorB = 11, APlusB = 12, AReplB = 13,
};
constexpr int kOperatorCount = 14;
Colour composite(Op op, const Colour& A, const Colour& B);
const char* opName(Op op);  // "QM_A_OVER_B", ...

// An affine transform in POV-Ray's sense: `forward` carries the texture's own
// space to the space it is placed in, `inverse` the other way. Both are kept
// (as POV-Ray's TRANSFORM does) so no matrix is inverted numerically.
// Matrices act on column vectors: p' = forward * vec4(p, 1).
struct Transform {
    Mat4 forward{1.0};
    Mat4 inverse{1.0};

    static Transform scale(const Vec3& s);
    static Transform translate(const Vec3& t);
    static Transform rotate(const Vec3& degrees);  // POV-Ray order: x, then y, then z
    static Transform matrix(const Mat4& m);        // inverse computed with glm::inverse

    // The transform that applies *this first, then `then`.
    Transform followedBy(const Transform& then) const;
    std::string toString() const;
};

// The rotation of POV-Ray's `rotate <x, y, z>` (degrees): about x, then y,
// then z, i.e. Rz Ry Rx acting on column vectors.
Mat3 rotationXYZ(const Vec3& degrees);

}  // namespace qmap
