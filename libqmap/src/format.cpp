#include "format.h"

#include <qmap/colour.h>
#include <qmap/composite.h>
#include <qmap/params.h>
#include <qmap/stack.h>

#include <charconv>
#include <cmath>

namespace qmap::detail {

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    // The fewest digits that read back as v (std::to_chars), written as a
    // scene writes numbers: "200", "0.3", "1234567", "0.0001"; scientific
    // ("1e-06", "1e+16") only for magnitudes outside 1e-5..1e16.
    char buf[32];
    const double a = std::fabs(v);
    const bool scientific = a != 0.0 && (a < 1e-5 || a >= 1e16);
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v,
                                                 scientific ? std::chars_format::scientific : std::chars_format::fixed);
    return std::string(buf, r.ptr);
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


namespace {
using detail::number;

std::string adaptive(const Adaptive& a) {
    return "{" + number(a.value) + ", base " + number(a.base) + ", bands " + number(a.bands) + "}";
}
std::string noise(const NoiseBoxParams& n) {
    return "{range <" + number(n.lo) + ", " + number(n.hi) + ">, samples " + number(n.samples) +
           ", period " + number(n.period) + ", seed " + number(n.seed) + "}";
}
std::string optional(const char* name, const std::optional<double>& v) {
    return v ? std::string(", ") + name + " " + number(*v) : "";
}
std::string compositeParams(const CompositeParams& c) {
    std::string s = "{";
    if (c.colourMap.empty()) {
        s += "color " + c.colour.toString();
    } else {
        s += "color_map [";
        for (std::size_t i = 0; i < c.colourMap.size(); ++i) {
            const ColourMapEntry& e = c.colourMap[i];
            s += (i ? ", " : "") + number(e.value) + ": <" + number(e.rgb.r) + ", " + number(e.rgb.g) + ", " +
                 number(e.rgb.b) + "> a " + number(e.alpha);
        }
        s += "]";
    }
    s += std::string(", operators ") + opName(toOp(c.operator1)) + ", " + opName(toOp(c.operator2));
    if (!c.operatorBands.empty()) {
        s += " {";
        for (std::size_t k = 0; k < c.operatorBands.size(); ++k)
            s += std::string(k ? ", <" : "<") + opName(toOp(c.operatorBands[k][0])) + ", " +
                 opName(toOp(c.operatorBands[k][1])) + ">";
        s += "}";
    }
    if (c.restoreLight) s += ", restore_light";
    if (c.restoreDiffuse) s += ", restore_diffuse";
    return s + "}";
}
}  // namespace

std::string QMapParams::toString() const {
    std::string s = "QMapParams{" + objectFromQMap.toString();
    const FrameAdaptation& fa = frameAdaptation;
    if (fa.scaleBands != 0.0 || fa.scaleBase != Vec3(1.0) || fa.rotateBands != 0.0 || fa.rotateBase != Vec3(0.0)) {
        s += ", scale_base " + detail::vec(fa.scaleBase) + ", scale_bands " + number(fa.scaleBands) + ", rotate_base " +
             detail::vec(fa.rotateBase) + ", rotate_bands " + number(fa.rotateBands);
    }
    s += ", squiggle {amplitude " + adaptive(squiggle.amplitude) + ", wavelength " +
         adaptive(squiggle.wavelength) + ", amplitude_noise " + noise(squiggle.amplitudeNoise) +
         ", wavelength_noise " + noise(squiggle.wavelengthNoise) + "}";
    if (fracture) {
        s += ", fracture {angle " + number(fracture->angle) + ", period " + number(fracture->period) +
             ", samples " + number(fracture->samples) + ", seed " + number(fracture->seed);
        if (fracture->angleBase != 1.0 || fracture->angleBands != 0.0) {
            s += ", angle_base " + number(fracture->angleBase) + ", angle_bands " + number(fracture->angleBands);
        }
        s += "}";
    }
    s += ", gap " + adaptive(gap) + ", width " + adaptive(width);
    for (const SlabSetParams& ss : slabSets) {
        s += ", slab_set {normal " + detail::vec(ss.normal) + ", origin " + detail::vec(ss.origin) +
             optional("gap", ss.gap) + optional("gap_base", ss.gapBase) + optional("gap_bands", ss.gapBands) +
             optional("width", ss.width) + optional("width_base", ss.widthBase) +
             optional("width_bands", ss.widthBands) + "}";
    }
    for (const PatternParams& t : patterns) {
        s += ", pattern {" + (t.pattern ? t.pattern->describe() : std::string("none")) + " threshold " +
             adaptive(t.threshold) + "}";
    }
    if (!widthAdjust) s += ", width_adjust off";
    if (!filter) s += ", filter off";
    if (screenGap != 0.0) s += ", screen_gap " + number(screenGap) + " of " + number(imageWidth) + " pixels";
    if (!screenForeshortening) s += ", screen_foreshortening off";
    if (tone.on) {
        s += ", tone";
        if (tone.gamma != 1.0) s += " gamma " + number(tone.gamma);
        if (!tone.curve.empty()) {
            s += " curve {";
            for (std::size_t i = 0; i < tone.curve.size(); ++i)
                s += std::string(i ? " [" : "[") + number(tone.curve[i][0]) + ", " + number(tone.curve[i][1]) + "]";
            s += "}";
        }
    }
    s += ", marks {";
    for (std::size_t i = 0; i < marks.size(); ++i) s += (i ? ", \"" : "\"") + marks[i] + "\"";
    s += "}, in " + compositeParams(in) + ", out " + compositeParams(out);
    s += ", light_opacity " + number(lightOpacity);
    if (diffuseOpacity) s += ", diffuse_opacity " + number(*diffuseOpacity);
    return s + "}";
}

std::string Stack::toString() const {
    std::string s = "Stack{";
    for (std::size_t i = 0; i < maps_.size(); ++i) s += (i ? ", " : "") + maps_[i].params().toString();
    return s + "}";
}

}  // namespace qmap
