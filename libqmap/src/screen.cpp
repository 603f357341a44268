// Screen-stable marks: the octave and the fade (qmap/screen.h).
#include <qmap/screen.h>

#include "screen.h"

#include <cmath>

namespace qmap {

double screenFade(double phase) {
    if (!(phase > kScreenFadeStart)) return 1.0;
    if (!(phase < kScreenFadeEnd)) return 0.0;
    const double t = (phase - kScreenFadeStart) / (kScreenFadeEnd - kScreenFadeStart);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

ScreenOctave screenOctave(double extent, double gap, double targetPixels) {
    ScreenOctave o;
    const double x = 2.0 * targetPixels * extent / gap;  // 2 T f / g = 2^lambda
    if (!(x > 0.0) || !std::isfinite(x)) return o;         // no footprint: octave 0, no fade
    const double lambda = std::log2(x);
    double level = std::floor(lambda);
    double phase = lambda - level;
    if (level > kScreenMaxOctave) level = kScreenMaxOctave, phase = 1.0;   // the coarsest: no in-betweens
    if (level < -kScreenMaxOctave) level = -kScreenMaxOctave, phase = 0.0; // the finest: all of them
    o.octave = static_cast<int>(level);
    o.phase = phase;
    o.fade = screenFade(phase);
    return o;
}

double screenSlabCoverage(double d, double g, double w, const ScreenOctave& o, double f) {
    return detail::screenSlab(d, g, w, o, f > 0.0 && std::isfinite(f) ? f : 0.0);
}

}  // namespace qmap
