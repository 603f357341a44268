// G's slab sets (Eq. 8-13): sets of parallel slabs that partition space.
#pragma once

#include <qmap/adaptation.h>
#include <qmap/detail/folded_slabs.h>
#include <qmap/params.h>
#include <qmap/vec.h>

#include <string>
#include <vector>

namespace qmap {
namespace detail {
struct SetFrame;  // src/slab_kernel.h
}  // namespace detail

// Eq. 11-13 per the contract's Interpretation: a slab of total width w is
// centred on each plane d = k g, so with e = d - g floor(d/g) the point is in
// iff e < w/2 or e > g - w/2.
bool inSlab(double d, double g, double w);

// The box-filtered slab train: the fraction of the interval
// [d - f/2, d + f/2] that lies in the slabs of width w and period g (Eq. 11-13,
// centred slabs), by the closed-form integral of the pulse train, exact for
// any number of slabs under the interval. f <= 1e-9 g (or not finite): the
// point test inSlab(d, g, w), 0 or 1.
double slabCoverage(double d, double g, double w, double f);

// Eq. 10: the width seen on a surface with unit normal n: w |n x m| (n, m
// of unit length).
double adjustedWidth(double w, const Vec3& n, const Vec3& m);

// Eq. 10 through a warp of Jacobian J (the squiggle's, Eq. 5): R bends the
// slabs, so the factor that keeps the band on the surface w wide is
// |(I + J)^T m x n| in place of |m x n| (n, m unit; exact to first order in
// the band's width). Returned as the change to |m x n|.
double warpedWidthChange(const Mat3& J, const Vec3& m, const Vec3& n);

// m / |m| for a finite non-zero m, exact in range for every such m (tiny and
// huge components included); <0, 0, 1> for a zero or non-finite m.
Vec3 unitNormal(const Vec3& m);

// One compiled slab set: unit normal m, origin q, adapted gap and width.
struct SlabSet {
    Vec3 normal{0.0, 0.0, 1.0};  // m, unit length
    Vec3 origin{0.0, 0.0, 0.0};  // q
    double originDotNormal = 0.0;  // q . m, so d = x . m - q . m
    AdaptiveTable gap;    // Eq. 8
    AdaptiveTable width;  // Eq. 9
    std::string toString() const;
};

// The one to three slab sets of a Q-map; set s is bit s of r (Eq. 14).
class SlabSets {
public:
    static constexpr int kMaxSets = 3;

    SlabSets() = default;
    explicit SlabSets(const QMapParams& p);  // empty slabSets: normals z, x, y

    int count() const { return count_; }
    const SlabSet& operator[](int s) const { return sets_[s]; }

    // The sets adapted to one intensity (Eq. 8, 9), before Eq. 10. Unused
    // sets have g = 1, 1/g = 1 and w = 0.
    struct Adapted {
        double g[kMaxSets], invG[kMaxSets], w[kMaxSets];
    };
    Adapted adapt(double I) const;

    // Eq. 10-14: r = sum over sets of In_s << s for point x with unit normal
    // n (n used only when adjust, i.e. width_adjust on). widthChange, when
    // given, adds to each set's Eq. 10 factor (warpedWidthChange).
    unsigned index(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust,
                   const double* widthChange = nullptr) const;

    // (The filtered counterpart, with each set's slab train box-filtered over
    // the footprint, is internal to the library: it computes each footprint
    // extent only when needed.)

    std::size_t bytes() const;
    std::string toString() const;

    // The sets carried back to object space through M (Eq. 1, 4, 13), for
    // Q-maps without squiggle and fracture (detail::FoldedSlabs says how);
    // qmapFromObject is M, objectFromQMap M^-1's linear part. The folded
    // sets' per-point evaluation is internal to the library.
    detail::FoldedSlabs fold(const Mat4& qmapFromObject, const Mat3& objectFromQMap) const;

    // Not part of the API: the frame stage of the slab kernel
    // (src/slab_kernel.h) for the Q-map-space point x with unit normal n.
    detail::SetFrame frameAt(const Vec3& x, const Vec3& n, const double* widthChange) const;
    // Not part of the API either: index() on Stack::shade's path for the
    // instruction set Isa, a tag type of libqmap's own sources
    // (src/shade_path.cpp defines and instantiates it; qmap/isa.h).
    template <class Isa>
    unsigned indexOn(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust, const double* widthChange) const;

private:
    int count_ = 0;
    SlabSet sets_[kMaxSets];
    // The normals m_s and q . m_s as structure of arrays for the kernel; zero
    // for unused sets.
    double normalX_[kMaxSets] = {}, normalY_[kMaxSets] = {}, normalZ_[kMaxSets] = {};
    double originDotNormal_[kMaxSets] = {};
};

}  // namespace qmap
