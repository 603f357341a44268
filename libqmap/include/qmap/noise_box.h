// Noise box {[lo, hi], N, D} (Eq. 6): a seeded, periodic, continuous random
// function of position.
#pragma once

#include <qmap/params.h>
#include <qmap/vec.h>

#include <glm/vec2.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace qmap {

// Values are drawn at the N^3 vertices of an N x N x N lattice over a cube of
// edge D; the lattice repeats with period D in every axis, so vertex N is
// vertex 0 and the function is continuous across voxel and tile faces. The
// value at y is the trilinear interpolation at u = N * (y/D - floor(y/D)).
// Vertex values are lo + (hi - lo) * U, U uniform in [0, 1) from the seeded
// hash of (integer part of seed, stream, vertex index); `stream` keeps two
// boxes with the same seed independent. A box with lo == hi stores no lattice.
class NoiseBox {
public:
    NoiseBox() = default;  // the constant 1
    NoiseBox(const NoiseBoxParams& p, std::uint64_t stream);

    double operator()(const Vec3& y) const {
        return lattice_.empty() ? lo_ : interpolate(y);
    }
    // The gradient of the value at y (per unit of y): the trilinear
    // interpolation's, piecewise constant along each axis; 0 when constant.
    Vec3 gradient(const Vec3& y) const;
    // The stored value at lattice vertex (i, j, k), indices taken modulo N.
    double vertex(int i, int j, int k) const;

    bool constant() const { return lattice_.empty(); }
    int samples() const { return n_; }
    double period() const { return period_; }
    std::size_t bytes() const { return lattice_.size() * sizeof(double); }
    std::string toString() const;

private:
    double interpolate(const Vec3& y) const;
    // operator() and gradient() on Stack::shade's path for the instruction
    // set Isa (src/shade_path.cpp).
    template <class Isa>
    double valueOn(const Vec3& y) const;
    template <class Isa>
    Vec3 gradientOn(const Vec3& y) const;
    double lo_ = 1.0, hi_ = 1.0;
    int n_ = 1;
    double period_ = 1.0, invPeriod_ = 1.0;
    double scale_ = 1.0;  // N / D, as N * (1 / D)
    std::uint32_t modBias_ = 0;  // cell mod N without a division (fastmath.h, SmallModulus)
    std::uint64_t modMul_ = 0;
    std::vector<double> lattice_;  // (N + 1)^3: index (i * (N + 1) + j) * (N + 1) + k, vertex N = vertex 0
    friend class NoisePair;
};

// Two noise boxes read at the same point, as R reads A and Lambda (Eq. 5).
// When both have lattices of the same N and D the values are interleaved so
// one cell lookup serves both; the results are those of the two boxes.
class NoisePair {
public:
    NoisePair() = default;
    NoisePair(const NoiseBox& a, const NoiseBox& b);
    glm::dvec2 operator()(const Vec3& y) const;  // (a(y), b(y))
    // (a(y), b(y)) as operator() gives them, and their gradients.
    glm::dvec2 withGradients(const Vec3& y, Vec3& a, Vec3& b) const;
    std::size_t bytes() const { return a_.bytes() + b_.bytes() + lattice_.size() * sizeof(glm::dvec2); }

    // Stack::shade's paths (qmap/isa.h): the functions above compiled for
    // the instruction set Isa, a tag type of libqmap's own sources
    // (src/shade_path.cpp defines and instantiates them; not for callers).
    template <class Isa>
    glm::dvec2 valueOn(const Vec3& y) const;
    template <class Isa>
    glm::dvec2 withGradientsOn(const Vec3& y, Vec3& a, Vec3& b) const;

private:
    NoiseBox a_, b_;  // used when the lattices are not shared
    int n_ = 1;
    double scale_ = 1.0;
    std::uint32_t modBias_ = 0;
    std::uint64_t modMul_ = 0;
    std::vector<glm::dvec2> lattice_;  // (a, b) per vertex when shared
};

}  // namespace qmap
