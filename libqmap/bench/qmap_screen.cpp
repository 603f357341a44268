// qmap_screen: the surface-point measure of screen-stable marks for
// bench/screen.sh. For a dolly toward the hatched wall of
// bench/screen/scenes/screen_wall.pov (screen_sim.h's WallCamera), prints
// the share of ink surface points that change between consecutive frames,
// all of them and those not in a fading octave (nor, with
// screen_foreshortening on, where the frequency clamp changes a set's
// contrast), without screen_gap ("object"), with it and screen_foreshortening
// off ("screen", the wall's lines across its slant kept at the target) and on
// ("foreshortened", the option's default).
//   qmap_screen [WIDTH HEIGHT FRAMES STEP AXIS]   (default 640 240 16 0.04 x)
// AXIS x: toward the wall (the scene's dolly, Camera_X); z: along it.
#include <qmap/qmap.h>

#include "screen_sim.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    const int W = argc > 1 ? std::atoi(argv[1]) : 640, H = argc > 2 ? std::atoi(argv[2]) : 240;
    const int frames = argc > 3 ? std::atoi(argv[3]) : 16;
    const double step = argc > 4 ? std::atof(argv[4]) : 0.04;  // the camera's move per frame
    const bool toward = !(argc > 5 && argv[5][0] == 'z');
    const struct {
        const char* name;
        double screenGap;
        bool foreshortening;
    } configs[] = {{"object", 0.0, false}, {"screen", 0.02, false}, {"foreshortened", 0.02, true}};
    for (const auto& c : configs) {
        qmap::QMapParams p;
        qmap::SlabSetParams s;
        s.normal = qmap::Vec3(0.0, 0.0, 1.0);
        p.slabSets = {s};
        p.marks = {"01"};
        p.gap.value = 0.05;
        p.width.value = 0.015;
        p.screenGap = c.screenGap;
        p.screenForeshortening = c.foreshortening;
        p.imageWidth = W;
        const qmap::QMap m(p);
        const qmap::sim::Swimming r = qmap::sim::swimming(m, W, H, frames, step, 4.0, toward);
        std::printf("%s %s %g a frame: ink %ld changed %ld fading %ld (%.3f) fading_changed %ld clamp_changed %ld "
                    "share_all %.5f share_not_fading %.5f\n",
                    c.name, toward ? "toward the wall" : "along it", step, r.ink, r.changed, r.fading,
                    r.ink ? static_cast<double>(r.fading) / r.ink : 0.0, r.fadingChanged, r.clampChanged, r.shareAll(),
                    r.share());
    }
    return 0;
}
