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

double screenContrast(double pixels) { return detail::screenContrast(pixels); }

double ScreenOctave::contrast(double adaptedGap) const {
    return crowding > 0.0 ? detail::screenContrast(adaptedGap * crowding) : 1.0;
}

ScreenOctave screenOctave(double extent, double gap, double targetPixels) {
    return detail::octaveOf(2.0 * targetPixels * extent / gap, true);
}

double screenSlabCoverage(double d, double g, double w, const ScreenOctave& o, double f) {
    return detail::screenSlab(d, g, w, o, f > 0.0 && std::isfinite(f) ? f : 0.0);
}

}  // namespace qmap
