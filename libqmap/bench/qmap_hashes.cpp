// Bit-identity check for optimisations: hashes Stack::shade, QMap::coverage
// and QMap::inside over random Q-maps and stacks (plain, squiggled,
// fractured; random transforms, sets, bands, marks, operators, colour maps,
// filter and width_adjust on and off; then, as kinds 3 and 4, frames and
// fracture angles that adapt to I, and screen_gap with foreshortening on and
// off) and random inputs, degenerate ones included (zero, tiny, huge, Inf
// and NaN positions, normals, directions, footprints and lights). One line
// per group of points (kinds 0-2 first, then 3 and 4), then the total:
//   qmap_hashes [groups]  > before.txt   (old libqmap)
//   qmap_hashes [groups]  > after.txt    (new libqmap); diff the two
// The count of fractional coverages goes to stderr.
#include "bench_cases.h"  // qmap_bench::Rng (splitmix64)

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>
using namespace qmap;
struct Rng : qmap_bench::Rng {  // the benchmark's generator, with ranges
    double u(double a, double b) { return a + (b - a) * next(); }
    int i(int n) { return static_cast<int>(next() * n); }
    Vec3 vec(double a, double b) { return Vec3(u(a, b), u(a, b), u(a, b)); }
};
const double inf = std::numeric_limits<double>::infinity(), nan_ = std::nan("");
double weird(Rng& r, double normal) {
    switch (r.i(40)) {
        case 0:
            return 0.0;
        case 1:
            return -0.0;
        case 2:
            return inf;
        case 3:
            return nan_;
        case 4:
            return 1e-300;
        case 5:
            return 1e300;
        case 6:
            return 1e-160;
        case 7:
            return -inf;
        default:
            return normal;
    }
}
Vec3 weirdVec(Rng& r, Vec3 v) {
    if (r.i(30) == 0) return Vec3(0.0);
    if (r.i(30) == 0) return v * 1e-200;
    if (r.i(30) == 0) return v * 1e200;
    if (r.i(10) == 0) {
        v.x = weird(r, v.x);
        v.y = weird(r, v.y);
        v.z = weird(r, v.z);
    }
    return v;
}
Vec3 unit(Rng& r) {
    Vec3 v;
    do v = r.vec(-1, 1);
    while (v.x * v.x + v.y * v.y + v.z * v.z > 1 || v.x * v.x + v.y * v.y + v.z * v.z < 1e-6);
    return v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}
std::string mark(Rng& r, int sets) {
    std::string m;
    int n = 1 << sets;
    int kind = r.i(5);
    for (int k = 0; k < n; ++k) m += kind == 0 ? '1' : kind == 1 ? '0' : (r.i(2) ? '1' : '0');
    return m;
}
CompositeParams comp(Rng& r) {
    CompositeParams c;
    double a = r.i(3) == 0 ? r.u(0, 1) : 1.0;
    c.colour = premultiply(Rgb{r.u(0, 1), r.u(0, 1), r.u(0, 1)}, a);
    if (r.i(4) == 0) {
        int n = 1 + r.i(4);
        double v = 0;
        for (int k = 0; k < n; ++k) {
            v += r.u(0, 1.0 / n);
            c.colourMap.push_back(ColourMapEntry{v, Rgb{r.u(0, 1), r.u(0, 1), r.u(0, 1)}, r.i(2) ? 1.0 : r.u(0, 1)});
        }
    }
    int common[] = {1, 1, 1, 3, 0, 2, 4, 5, 9, 12, 13};
    c.operator1 = r.i(3) ? common[r.i(11)] : r.i(14);
    c.operator2 = r.i(3) ? common[r.i(11)] : r.i(14);
    c.restoreLight = r.i(4) == 0;
    c.restoreDiffuse = r.i(4) == 0;
    return c;
}
QMapParams params(Rng& r, int kind) {
    QMapParams p;
    Transform t = Transform::scale(Vec3(r.u(0.05, 2), r.u(0.05, 2), r.u(0.05, 2)));
    if (r.i(2)) t = Transform::scale(Vec3(r.u(0.05, 1)));
    if (r.i(2)) t = t.followedBy(Transform::rotate(r.vec(-180, 180)));
    if (r.i(2)) t = t.followedBy(Transform::translate(r.vec(-3, 3)));
    p.objectFromQMap = t;
    int sets = r.i(4);  // 0 = default three
    for (int s = 0; s < sets; ++s) {
        SlabSetParams ss;
        ss.normal = r.i(3) ? r.vec(-1, 1) : Vec3(0, 0, 1);
        if (ss.normal == Vec3(0.0)) ss.normal = Vec3(1, 0, 0);
        if (r.i(2)) ss.origin = r.vec(-1, 1);
        if (r.i(4) == 0) ss.gap = r.u(0.1, 2);
        if (r.i(4) == 0) ss.width = r.u(0.0, 0.5);
        if (r.i(4) == 0) {
            ss.widthBands = 1 + r.i(5);
            ss.widthBase = r.u(1, 3);
        }
        p.slabSets.push_back(ss);
    }
    p.gap = Adaptive{r.u(0.2, 2), r.u(1, 3), static_cast<double>(r.i(4))};
    p.width = Adaptive{r.i(8) == 0 ? 0.0 : r.u(0.01, 0.6), r.u(1, 3), static_cast<double>(r.i(4))};
    if (r.i(10) == 0) p.width.value = p.gap.value * 2;  // slabs touch
    int ns = sets ? sets : 3;
    p.marks.clear();
    int nm = 1 + r.i(4);
    for (int k = 0; k < nm; ++k) p.marks.push_back(mark(r, ns));
    if (r.i(6) == 0) p.marks = {std::string(1 << ns, '1')};
    p.widthAdjust = r.i(4) != 0;
    p.filter = r.i(4) != 0;
    p.in = comp(r);
    p.out = comp(r);
    if (r.i(3) == 0) {
        p.in.operator1 = p.in.operator2 = 1;
        p.in.restoreLight = p.in.restoreDiffuse = false;
        p.in.colourMap.clear();
    }
    if (r.i(3) == 0) {
        p.out.operator1 = p.out.operator2 = 1;
        p.out.restoreLight = p.out.restoreDiffuse = false;
        p.out.colourMap.clear();
    }
    if (r.i(8) == 0) {
        p.in = p.out;
    }
    p.lightOpacity = r.i(3) ? 1.0 : r.u(0, 1);
    if (r.i(3) == 0) p.diffuseOpacity = r.u(0, 1);
    if (kind >= 1) {  // squiggle
        p.squiggle.amplitude = Adaptive{r.u(0.01, 0.3), r.u(1, 2), static_cast<double>(r.i(3))};
        p.squiggle.wavelength = Adaptive{r.u(0.3, 2), 1.0, 0.0};
        p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 4.0, 4.0, 1};
        p.squiggle.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 4.0, 4.0, 2};
    }
    if (kind >= 2) p.fracture = FractureParams{r.u(0, 60), r.u(1, 5), 1.0 + r.i(4), 3};
    return p;
}
// Kind 3: a frame that adapts to I (scale, rotate or both) and, on some, a
// fracture whose angle adapts and screen_gap; kind 4: screen_gap (section
// 5.9). Each over a plain, squiggled or fractured Q-map of params().
QMapParams extraParams(Rng& r, int kind) {
    QMapParams p = params(r, r.i(3));
    if (kind == 3) {
        FrameAdaptation& a = p.frameAdaptation;
        const int form = r.i(3);
        if (form != 1) a.scaleBase = Vec3(r.u(0.5, 2), r.u(0.5, 2), r.u(0.5, 2)), a.scaleBands = 2 + r.i(4);
        if (form != 0) a.rotateBase = r.vec(-60, 60), a.rotateBands = 2 + r.i(4);
        if (p.fracture && r.i(2)) p.fracture->angleBase = r.u(1.1, 1.4), p.fracture->angleBands = 2 + r.i(3);
        if (r.i(3) == 0) p.screenGap = r.u(0.005, 0.1), p.screenForeshortening = r.i(2) != 0;  // both (5.9)
    } else {
        p.screenGap = r.i(8) == 0 ? 1.0 : r.u(0.005, 0.1);
        p.screenForeshortening = r.i(2) != 0;
        p.imageWidth = r.i(2) ? 640.0 : r.u(16, 2000);
    }
    return p;
}
int main(int argc, char** argv) {
    int groups = argc > 1 ? atoi(argv[1]) : 300;  // of kinds 0-2; then groups / 5 of kinds 3 and 4
    std::uint64_t total = 1469598103934665603ull;
    long partial = 0, allpts = 0;
    for (int g = 0; g < groups + groups / 5; ++g) {
        Rng r{{static_cast<std::uint64_t>(g) * 7919 + 1}};
        int kind = g >= groups ? 3 + g % 2 : g % 10 < 7 ? 0 : g % 10 < 9 ? 1 : 2;
        std::vector<QMap> maps;
        int nmaps = r.i(5) == 0 ? 2 + r.i(3) : 1;
        for (int k = 0; k < nmaps; ++k) maps.push_back(QMap(kind < 3 ? params(r, kind) : extraParams(r, kind)));
        Stack st(maps);
        std::uint64_t h = 1469598103934665603ull;
        int npts = kind == 0 ? 3000 : kind < 3 ? 600 : 1500;
        for (int i = 0; i < npts; ++i) {
            ShadeInput in;
            in.position = weirdVec(r, r.vec(-4, 4));
            in.normal = weirdVec(r, unit(r) * r.u(0.5, 2));
            double I = r.u(-0.1, 1.1);
            in.light = Rgb{I, r.u(0, 1) * I, r.u(0, 1)};
            if (r.i(50) == 0) in.light.r = weird(r, I);
            in.diffuse = Rgb{r.u(0, 1), r.u(0, 1), r.u(0, 1)};
            in.diffuseOpacity = r.u(0, 1);
            int fk = r.i(10);
            if (fk < 3) {
                in.footprint = 0.0;
            } else {
                Vec3 d = unit(r);
                if (d.x * in.normal.x + d.y * in.normal.y + d.z * in.normal.z > 0 && r.i(4)) d = -d;
                if (r.i(20) == 0) d = Vec3(0.0);
                in.direction = weirdVec(r, d * r.u(0.5, 2));
                in.footprint = fk < 8 ? r.u(0.0, 0.05) : fk == 8 ? r.u(0.05, 3) : weird(r, r.u(0, 1e-9));
                if (r.i(20) == 0) in.footprint = weird(r, in.footprint);
                if (kind == 4 && r.i(3) == 0) in.pixelFootprint = in.footprint * (r.i(10) ? r.u(1, 4) : weird(r, 2.0));
            }
            ShadeResult c = st.shade(in);
            double v[4] = {c.r, c.g, c.b, c.a};
            const unsigned char* b = reinterpret_cast<const unsigned char*>(v);
            for (std::size_t k = 0; k < sizeof v; ++k) h = (h ^ b[k]) * 1099511628211ull;
            // also coverage and inside of the first map
            double P = maps[0].coverage(in, I);
            bool ins = maps[0].inside(in.position, in.normal, I);
            partial += P > 0 && P < 1;
            allpts++;
            std::uint64_t pb;
            std::memcpy(&pb, &P, 8);
            h = (h ^ pb) * 1099511628211ull;
            h = (h ^ ins) * 1099511628211ull;
        }
        std::printf("%d %d %016llx\n", g, kind, (unsigned long long)h);
        total = (total ^ h) * 1099511628211ull;
    }
    std::printf("total %016llx\n", (unsigned long long)total);
    std::fprintf(stderr, "partial %ld of %ld\n", partial, allpts);
}
