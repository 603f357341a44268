// Shades a fixed number of points through one libqmap case, for callgrind:
//   valgrind --tool=callgrind --toggle-collect='qmap_bench_shade*' qmap_points full 40960
// gives the instructions per point as Ir / count (repeatable on a loaded
// machine, unlike ns). Cases (bench_cases.h): plain, plainf, full, fullf,
// stack4, photoreal (plainf and fullf shade points with a footprint), and
// plainframe, plainframef, fullframe, fullframef (a frame that adapts to I).
// Prints a checksum so the work cannot be optimised away.
#include "bench_cases.h"

#include <qmap/isa.h>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace qmap_bench;

extern "C" __attribute__((noinline)) double qmap_bench_shade(const Stack& stack, const std::vector<ShadeInput>& pts,
                                                             long count) {
    double sum = 0.0;
    for (long i = 0; i < count; ++i) {
        const ShadeResult r = stack.shade(pts[static_cast<std::size_t>(i) & 4095]);
        sum += r.r + r.g + r.b + r.a;
    }
    return sum;
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: qmap_points plain|plainf|full|fullf|stack4|photoreal|plainframe|plainframef|fullframe|fullframef|plaintone|plainftone [count]\n");
        return 2;
    }
    const std::string name = argv[1];
    if (!isCase(name)) {
        std::fprintf(stderr, "qmap_points: unknown case %s\n", name.c_str());
        return 2;
    }
    const long count = argc > 2 ? std::atol(argv[2]) : 40960;
    const Stack stack = makeCase(name);
    const std::vector<ShadeInput>& pts = pointsOf(name);  // built outside the measured function
    std::fprintf(stderr, "qmap_points: the %s path\n", isaName(activeIsa()));
    const double sum = qmap_bench_shade(stack, pts, count);
    // FNV-1a over the bits of every result: equal hashes, equal pixels.
    std::uint64_t h = 1469598103934665603ull;
    for (const ShadeInput& in : pts) {
        const ShadeResult r = stack.shade(in);
        const double v[4] = {r.r, r.g, r.b, r.a};
        const unsigned char* b = reinterpret_cast<const unsigned char*>(v);
        for (std::size_t i = 0; i < sizeof v; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    std::printf("%s %ld %.17g %016llx\n", name.c_str(), count, sum, static_cast<unsigned long long>(h));
    return 0;
}
