// Memory per Q-map, against the paper's storage figure: "each [Q-map] requires
// space for 41 + |H| numbers" (P. Hall 1999, sec. 5; 29 for M, R, N and their
// adaptation, 6 + |H| for G, 16 for K). Prints a table and checks the bounds
// documented in libqmap/include/qmap/validate.h (tables of one Q-map < 24 MB).
//
// Measured per Q-map: sizeof(QMap) (the value a finish holds: parameters,
// cached frame, shared_ptr), the heap its parameters own (vectors, strings),
// and QMap::tableBytes() (the shared, immutable tables). The heap actually
// allocated is also measured with mallinfo2 over 10,000 distinct Q-maps.
#include <qmap/qmap.h>
#include <qmap/stack.h>

#include "test_models.h"  // libqmap/src: the Q-maps the tests share

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

using namespace qmap;

namespace {

std::size_t paramHeap(const QMapParams& p) {
    std::size_t b = p.slabSets.capacity() * sizeof(SlabSetParams) + p.marks.capacity() * sizeof(std::string);
    for (const std::string& m : p.marks) b += m.capacity() > 15 ? m.capacity() + 1 : 0;  // SSO
    b += (p.in.colourMap.capacity() + p.out.colourMap.capacity()) * sizeof(ColourMapEntry);
    return b;
}

QMapParams hatch(int i) {  // the README's example, varied so that no two share tables
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.05 + i * 1e-6));
    p.gap = Adaptive{1.0 + i * 1e-6, 2.0, 3.0};
    p.width = Adaptive{0.25, 1.0, 0.0};
    p.marks = {"01111111", "00000001"};
    return p;
}

QMapParams full() {  // every stage, the paper's Fig. 7 kind of Q-map
    QMapParams p = hatch(0);
    p.squiggle.amplitude = Adaptive{0.2, 1.0, 0.0};
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 4.0, 1.0};
    p.squiggle.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 4.0, 2.0};
    p.fracture = FractureParams{15.0, 4.0, 4.0, 3.0};
    return p;
}

QMapParams largest() { return qmap::test::largestModel(); }  // every table at its limit

void row(const char* name, const QMapParams& p) {
    const QMap q(p);
    const std::size_t numbers = 41 + p.marks.size();
    const std::size_t own = sizeof(QMap) + paramHeap(p), tables = q.tableBytes();
    std::printf("%-26s |H| %3zu  paper %4zu numbers = %6zu B   ours: QMap %5zu B + tables %9zu B = %9zu B (%.1fx)\n",
                name, p.marks.size(), numbers, numbers * sizeof(double), own, tables, own + tables,
                double(own + tables) / double(numbers * sizeof(double)));
}

}  // namespace

int main() {
    std::printf("sizeof(QMap) %zu B, sizeof(QMapParams) %zu B, sizeof(Stack) %zu B\n", sizeof(QMap),
                sizeof(QMapParams), sizeof(Stack));
    row("defaults", QMapParams{});
    row("hatch (README example)", hatch(0));
    row("every stage (Fig. 7 kind)", full());
    row("every table at its limit", largest());

    // Heap really allocated, per distinct Q-map (10,000 of them).
    const int n = 10000;
    const std::size_t before = mallinfo2().uordblks;
    std::vector<std::unique_ptr<QMap>> maps;
    maps.reserve(n);
    const std::size_t reserved = mallinfo2().uordblks;
    for (int i = 0; i < n; ++i) maps.push_back(std::make_unique<QMap>(hatch(i)));
    const std::size_t after = mallinfo2().uordblks;
    std::printf("10,000 distinct hatch Q-maps: %zu B of heap each (malloc's count, tables and parameters)\n",
                (after - reserved) / n);
    (void)before;

    const QMap big(largest());
    if (big.tableBytes() >= (std::size_t{24} << 20)) {
        std::fprintf(stderr, "qmap_memory: largest tables %zu B exceed the documented 24 MB\n", big.tableBytes());
        return 1;
    }
    if ((after - reserved) / n > 16384) {
        std::fprintf(stderr, "qmap_memory: a plain Q-map takes more than 16 KB\n");
        return 1;
    }
    return 0;
}
