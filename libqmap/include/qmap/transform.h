// Affine transforms in POV-Ray's sense, with both directions kept.
#pragma once

#include <qmap/vec.h>

#include <string>

namespace qmap {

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
