// R, the random "squiggle" transform (Eq. 5, 6).
#pragma once

#include <qmap/adaptation.h>
#include <qmap/noise_box.h>
#include <qmap/params.h>
#include <qmap/vec.h>

#include <string>

namespace qmap {

// Eq. 5: each component of y moves by
//   dy_i = a A(y) cos(2 pi sqrt(y_j^2 + y_k^2) / (lambda Lambda(y))),
// (i, j, k) in {(1,2,3), (2,3,1), (3,1,2)}, with a and lambda adapted to I
// (Eq. 8 form) and A, Lambda noise boxes read at y. R bends the slab sets'
// planes; Eq. 10 follows them through R's Jacobian (jacobian(),
// warpedWidthChange in slab_set.h).
class Squiggle {
public:
    static constexpr std::uint64_t kAmplitudeStream = 0xA;
    static constexpr std::uint64_t kWavelengthStream = 0xB;

    Squiggle() = default;  // the identity
    explicit Squiggle(const SquiggleParams& p);

    // True when a = 0 at every intensity: R is the identity.
    bool identity() const { return identity_; }
    Vec3 operator()(const Vec3& y, double I) const {
        return identity_ ? y : apply(y, amplitude_.at(I), wavelength_.at(I));
    }
    // The same with a and lambda already adapted (a = amplitudeAt(I), ...):
    // the hot path reads them from a per-band table.
    Vec3 apply(const Vec3& y, double amplitude, double wavelength) const {
        return identity_ ? y : squiggled(y, amplitude, wavelength);  // inline: no call without a squiggle
    }
    // J_R at y, dR/dy - I (column m: the derivative along y_m), analytic:
    // the noise boxes are trilinear. Zero for the identity.
    Mat3 jacobian(const Vec3& y, double amplitude, double wavelength) const {
        Mat3 J;
        applyWithJacobian(y, amplitude, wavelength, J);
        return J;
    }
    // apply() and J_R at once, from one noise lookup (the same bits as apply).
    Vec3 applyWithJacobian(const Vec3& y, double amplitude, double wavelength, Mat3& J) const;
    double amplitudeAt(double I) const { return amplitude_.at(I); }
    double wavelengthAt(double I) const { return wavelength_.at(I); }
    const AdaptiveTable& amplitudeTable() const { return amplitude_; }
    const AdaptiveTable& wavelengthTable() const { return wavelength_; }

    std::size_t bytes() const;
    std::string toString() const;

    // Stack::shade's paths (qmap/isa.h): the functions above compiled for
    // the instruction set Isa, a tag type of libqmap's own sources
    // (src/shade_path.cpp defines and instantiates them; not for callers).
    template <class Isa>
    Vec3 applyOn(const Vec3& y, double amplitude, double wavelength) const;
    template <class Isa>
    Vec3 applyWithJacobianOn(const Vec3& y, double amplitude, double wavelength, Mat3& J) const;

private:
    Vec3 squiggled(const Vec3& y, double amplitude, double wavelength) const;  // a != 0
    template <class Isa>
    Vec3 squiggledOn(const Vec3& y, double amplitude, double wavelength) const;
    bool identity_ = true;
    AdaptiveTable amplitude_, wavelength_;
    NoisePair noise_;  // A and Lambda, read together
    std::string noiseText_;
};

}  // namespace qmap
