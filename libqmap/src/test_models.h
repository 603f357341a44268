// Q-maps shared by the unit tests, the benchmarks and the hardening tests.
#pragma once

#include <qmap/composite.h>
#include <qmap/params.h>
#include <qmap/validate.h>

#include <cstddef>

namespace qmap::test {

// The full model: every stage on (squiggle with noise boxes, fracture, three
// adapted sets, three marks, a colour map). `scale` sets the marks' size (M = scale, then rotate <10, 20, 30>).
inline QMapParams fullModel(double fractureSamples = 4.0, double seed = 1.0, double scale = 0.25) {
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(scale)).followedBy(Transform::rotate(Vec3(10.0, 20.0, 30.0)));
    p.squiggle.amplitude = Adaptive{0.1, 2.0, 2.0};
    p.squiggle.wavelength = Adaptive{0.7, 1.0, 0.0};
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 4.0, seed};
    p.squiggle.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 4.0, seed + 1.0};
    p.fracture = FractureParams{15.0, 4.0, fractureSamples, seed + 2.0};
    p.gap = Adaptive{0.5, 2.0, 3.0};
    p.width = Adaptive{0.1, 2.0, 3.0};
    p.marks = {"11111111", "01111111", "00000001"};
    p.in.colour = Colour{0.0, 0.0, 0.0, 1.0};
    p.out.colourMap = {ColourMapEntry{0.0, Rgb{0.2, 0.2, 0.3}, 1.0}, ColourMapEntry{1.0, Rgb{1.0, 1.0, 0.9}, 1.0}};
    p.out.operator2 = static_cast<double>(Op::AOverB);
    return p;
}

// Every table at its limit (validate.h's bounds): the largest Q-map a scene
// can make, for the memory tests.
inline QMapParams largestModel() {
    QMapParams p;
    p.squiggle.amplitude = Adaptive{0.1, 1.01, 4096.0};
    p.squiggle.wavelength = Adaptive{1.0, 1.01, 4096.0};
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 64.0, 4.0, 1.0};
    p.squiggle.wavelengthNoise = NoiseBoxParams{0.5, 1.5, 64.0, 3.0, 2.0};  // not shareable: two lattices
    p.fracture = FractureParams{15.0, 4.0, 64.0, 3.0};
    p.gap = Adaptive{1.0, 1.001, 4096.0};
    p.width = Adaptive{0.1, 1.001, 4096.0};
    p.marks.assign(kMaxMarks, "01111111");
    for (std::size_t i = 0; i < kMaxColourMapEntries; ++i) {
        p.in.colourMap.push_back(ColourMapEntry{i / 256.0, Rgb{}, 1.0});
        p.out.colourMap.push_back(ColourMapEntry{i / 256.0, Rgb{}, 1.0});
    }
    return p;
}

}  // namespace qmap::test
