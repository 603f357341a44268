// Colours: straight (light, pigment) and premultiplied Porter-Duff (Eq. 3,
// Fig. 12), and the entries of a colour map over the intensity I.
#pragma once

#include <string>

namespace qmap {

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

// The opacity of a POV-Ray style colour with filter and transmit (the
// contract's 3.7 rule): alpha = 1 - filter - transmit.
inline double opacityOf(double filter, double transmit) { return 1.0 - filter - transmit; }

// One colour_map entry: a straight (not premultiplied) colour with opacity
// alpha = 1 - filter - transmit, at intensity `value`.
struct ColourMapEntry {
    double value = 0.0;
    Rgb rgb;
    double alpha = 1.0;

    // The entry a scene writes as [value color rgbft <r, g, b, filter, transmit>].
    static ColourMapEntry fromFilterTransmit(double value, const Rgb& rgb, double filter, double transmit) {
        return ColourMapEntry{value, rgb, opacityOf(filter, transmit)};
    }
    Colour premultiplied() const { return premultiply(rgb, alpha); }
};

}  // namespace qmap
