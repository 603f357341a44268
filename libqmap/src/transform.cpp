// M: the affine map from object to Q-map coordinates (Eq. 1, 4), built from
// POV-Ray-style transform items.
#include <qmap/transform.h>

#include "format.h"

#include <glm/trigonometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap {

namespace {
Mat4 diagonal(const Vec3& d) {
    Mat4 m(1.0);
    m[0][0] = d.x;
    m[1][1] = d.y;
    m[2][2] = d.z;
    return m;
}
}  // namespace

Transform Transform::scale(const Vec3& s) {
    return Transform{diagonal(s), diagonal(Vec3(1.0 / s.x, 1.0 / s.y, 1.0 / s.z))};
}

Transform Transform::translate(const Vec3& t) {
    Mat4 f(1.0), i(1.0);
    f[3] = glm::dvec4(t, 1.0);
    i[3] = glm::dvec4(-t, 1.0);
    return Transform{f, i};
}

Mat3 rotationXYZ(const Vec3& degrees) {
    const Vec3 r = glm::radians(degrees);
    const double cx = std::cos(r.x), sx = std::sin(r.x);
    const double cy = std::cos(r.y), sy = std::sin(r.y);
    const double cz = std::cos(r.z), sz = std::sin(r.z);
    Mat3 rx(1.0), ry(1.0), rz(1.0);  // column-major: m[col][row]
    rx[1][1] = cx; rx[1][2] = sx; rx[2][1] = -sx; rx[2][2] = cx;
    ry[0][0] = cy; ry[0][2] = -sy; ry[2][0] = sy; ry[2][2] = cy;
    rz[0][0] = cz; rz[0][1] = sz; rz[1][0] = -sz; rz[1][1] = cz;
    return rz * ry * rx;
}

// POV-Ray's rotate <a, b, c>; the inverse of a rotation is its transpose.
Transform Transform::rotate(const Vec3& degrees) {
    const Mat3 m = rotationXYZ(degrees);
    return Transform{Mat4(m), Mat4(glm::transpose(m))};
}

Transform Transform::matrix(const Mat4& m) {
    return Transform{m, glm::inverse(m)};
}

Transform Transform::followedBy(const Transform& then) const {
    return Transform{then.forward * forward, inverse * then.inverse};
}

std::string Transform::toString() const {
    return "Transform{forward " + detail::mat(forward) + "}";
}

}  // namespace qmap
