// N, the multi-valued "fracture" transform (Eq. 7).
#pragma once

#include <qmap/qmap.h>

#include <cstdint>
#include <string>
#include <vector>

namespace qmap {

// A cube of edge D_N, repeated periodically, is cut into N_N^3 boxes of edge
// h = D_N / N_N. Box (i, j, k) (global cell indices; its table entry is the
// indices modulo N_N) has centre c = ((i, j, k) + 1/2) h and a seeded random
// rotation m = Rz Ry Rx about c (x first), each angle uniform in
// [-theta, theta]. z lies in the rotated box when l = m^-1 (z - c) has every
// component in [-h/2, h/2); its image is then c + l and its normal m^-1 n.
// Only boxes whose centre is within 0.87 h (>= the circumradius sqrt(3)/2 h)
// can hold z, and they lie in the 27 cells around z's cell: a lookup looks
// at 8 of those (per axis, z's own cell and the nearer neighbour; the
// farther one is more than h away) and skips those beyond 0.87 h by squared
// distance before the 3x3 multiply. At most 8 images result.
class Fracture {
public:
    static constexpr int kMaxImages = 27;
    static constexpr std::uint64_t kStream = 0xF;
    static constexpr double kReach = 0.87;  // candidate radius, in units of h

    Fracture() = default;  // the identity
    explicit Fracture(const FractureParams& p);

    // True when theta = 0 (or no fracture was given): one image, z itself.
    bool identity() const { return identity_; }

    // Writes the images of z (and, when normals is not null, of n) and returns
    // how many (0..kMaxImages). Both arrays must have room for kMaxImages
    // (slots past the count may be overwritten as scratch).
    int operator()(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;

    int samples() const { return n_; }
    double boxEdge() const { return h_; }  // h
    // m^-1 of table box (i, j, k), 0 <= i, j, k < N_N.
    const Mat3& rotationInverse(int i, int j, int k) const {
        return inverse_[(static_cast<std::size_t>(i) * n_ + j) * n_ + k];
    }
    // Centre of the box with global cell indices (i, j, k): (index + 1/2) h.
    Vec3 boxCentre(double i, double j, double k) const {
        return Vec3((i + 0.5) * h_, (j + 0.5) * h_, (k + 0.5) * h_);
    }
    std::size_t bytes() const { return inverse_.size() * sizeof(Mat3); }
    std::string toString() const;

private:
    bool identity_ = true;
    int n_ = 1;
    double h_ = 1.0, invH_ = 1.0, invN_ = 1.0, reach2_ = 0.0, halfH_ = 0.5;
    double thetaDegrees_ = 0.0;
    std::vector<Mat3> inverse_;  // m^-1 per box, index (i * N + j) * N + k
};

}  // namespace qmap
