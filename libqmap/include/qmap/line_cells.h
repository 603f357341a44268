// Feature lines found in image space (docs/qmap-reference.md, section 14, "How"): the
// camera rays' own hits, one cell a pixel, tell where an edge may be near, so that the
// stencil of lines.h is traced only there (Saito and Takahashi's G-buffers, SIGGRAPH
// 1990; Ogaki and Georgiev, "Production ray tracing of feature lines", SIGGRAPH Asia
// 2018, keep rays for what image space cannot see).
//
// The renderer renders a block of pixels as usual, but leaves the lines of the camera
// rays' first hits out and keeps each pixel's cell. When the block's neighbours have
// their cells too (LineBlockGate), LineEdgeWindow marks the pairs of neighbouring
// cells between which a line could start, and each pixel whose surface draws lines and
// has a marked cell within its reach gets the stencil's lines (LineCellView gives the
// stencil's samples from the cells where no edge lies between). The rest keep their
// colour, which is what the stencil would have given them: no line is near.
//
// A cell is a pure function of its pixel (its camera ray), so the pixels do not depend
// on the block size, the block order or the number of threads.
#pragma once

#include <qmap/lines.h>
#include <qmap/vec.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace qmap {

// What a pixel's camera ray found first.
struct LineCell {
    LineHit hit;               // hit.hit false: nothing (the background)
    Vec3 direction{0.0};       // the camera ray's unit direction
    double pixelWorld = 0.0;   // the pixel's footprint at the hit, world units
    bool hasNormal = false;    // hit.normal is set (a surface with lines, or a cell traced for its own sake)
    bool unitFacing = false;   // hasNormal and hit.normal is not 0: facing is the unit normal, turned
    Vec3 facing{0.0};          // hasNormal: the unit normal turned toward the eye (setLineNormal)
    bool lined = false;        // the surface there draws lines (its style is the finish's)
    float reachProfile = 0.0f;  // lined: the profile's reach, pixels
    float reachOther = 0.0f;    // lined: the wider of the inner and boundary lines' reaches
    float cosPair = 1.0f;      // lined: cos of the pair angle; neighbours' normals turning by more mark an edge
    // What drawLines needs to draw the lines later without tracing the pixel again
    // (lined, one record): the style, the light it draws over, the Q-mapped lines'
    // mask, the ray's length to the hit and the image's width in the ray's pixels.
    const LineStyle* style = nullptr;
    Rgb light{0.0, 0.0, 0.0};
    double mask = 1.0, depth = 0.0, imageWidth = 0.0;
    int records = 0;      // how many times the hit's lines were recorded (layers of a texture)
    bool direct = false;  // the pixel's colour is `light` itself, opaque: lines may be drawn over it

    // lined: the widest kind's reach, pixels (0: nothing to draw here)
    float reach() const { return reachProfile > reachOther ? reachProfile : reachOther; }
};

// What a pair of neighbouring cells may start (lineEdgeBetween's bits).
constexpr unsigned kMayProfile = 1u;  // a profile: a miss, or a depth step
constexpr unsigned kMayOther = 2u;    // an inner or a boundary line

// The reach and pair angle a lined cell records (LineStyle::radiusPixels of every
// kind at the light's intensity I; `mask` is the Q-mapped lines' in-coverage there).
// The pair angle is the crease angle over (reach + 1) pixels: an inner line needs the
// normals to turn by the crease angle within its reach, so some neighbour pair turns
// by at least that.
void recordLineStyle(LineCell& cell, const LineStyle& style, double I, double imageWidth, double mask);
// Sets a cell's normal: hit.normal, hasNormal and facing.
void setLineNormal(LineCell& cell, const Vec3& normal);
// What a camera ray's lined hit records in its cell, in one call (a renderer's hook): its
// normal (setLineNormal), the style's reaches at the light's intensity (recordLineStyle), and
// what drawing its lines later needs: the style, the light, the mask and the image's width in
// the ray's pixels; one more record (records).
void recordLineHit(LineCell& cell, const Vec3& normal, const LineStyle& style, const Rgb& light, double imageWidth,
                   double mask);

// Which lines could start between two neighbouring cells (kMayProfile | kMayOther,
// 0 for none): one hits and the other not (a profile), a depth step the tangent
// planes do not explain (classify: a profile), two objects at one depth (a
// boundary), or normals turning by more than either lined cell's pair angle (an
// inner line). Both bits where a normal is unknown (a surface without lines).
namespace detail {
// lineEdgeBetween of two hits with known normals that are not one continuous surface
// within the pair angle (cosPair): what the two cells' classifications say (out of line)
unsigned lineEdgeClassified(const LineCell& a, const LineCell& b, double cosPair);
}
inline unsigned lineEdgeBetween(const LineCell& a, const LineCell& b) {
    if (a.hit.hit != b.hit.hit) return kMayProfile;  // a profile against the background
    if (!a.hit.hit) return 0;                        // background on both sides
    const bool same = a.hit.object == b.hit.object;
    if (same && !a.lined && !b.lined) return 0;  // neither draws: nothing of this pair is drawn
    if (!a.hasNormal || !b.hasNormal) return kMayProfile | kMayOther;  // unknown: let the stencil decide
    // The pair angle of the lined cells (the finer one); the depth test with each cell's own
    // ray and footprint, as the stencil would make it from either side.
    double cosPair = 1.0;
    if (a.lined) cosPair = a.cosPair;
    if (b.lined) cosPair = a.lined ? std::max<double>(cosPair, b.cosPair) : b.cosPair;
    // The common case: one object, both tangent planes through both points (classify's
    // continuity) and the normals within the pair angle: nothing starts here.
    if (same) {
        const Vec3 diff = b.hit.point - a.hit.point;
        const double tol = kContinuity * std::min(a.pixelWorld, b.pixelWorld);  // not fmin: a call to libm
        if (std::fabs(glm::dot(diff, a.facing)) <= tol && std::fabs(glm::dot(diff, b.facing)) <= tol &&
            glm::dot(a.facing, b.facing) >= cosPair)
            return 0;
    }
    return detail::lineEdgeClassified(a, b, cosPair);
}

// lineEdgeBetween's bits of the pairs of a block's cells (each cell's pair with its right
// and with its lower neighbour), each made by the first window that needs it: windows
// overlap, and a pair's bits are a pure function of its two cells, so any thread's are
// the same (a relaxed atomic byte each: kPairUnknown until made, then made(bits)).
class LinePairCache {
public:
    static constexpr uint8_t kPairUnknown = 0;  // zero, so that reset() is a memset
    static constexpr uint8_t made(unsigned bits) { return static_cast<uint8_t>(0x80u | bits); }
    static constexpr unsigned bitsOf(uint8_t stored) { return stored & 0x7fu; }
    void reset(size_t cells) {
        n_ = cells;
        bits_.reset(new std::atomic<uint8_t>[2 * cells]());  // value-initialised: kPairUnknown
    }
    void clear() { bits_.reset(), n_ = 0; }
    // cell i's two pairs: [0] to the right, [1] below; null past the cells reset() made
    std::atomic<uint8_t>* at(size_t i) const { return i < n_ ? &bits_[2 * i] : nullptr; }

private:
    std::unique_ptr<std::atomic<uint8_t>[]> bits_;
    size_t n_ = 0;
};

// The cells of a window of pixels [x0, x0 + w) x [y0, y0 + h) with the marks of
// lineEdgeBetween between each cell and its right and lower neighbours (both cells
// of a pair are marked, with the pair's bits), a bit a cell for each of the two bits,
// row by row: whether a mark lies in a square around a pixel is a few words' test, and
// one bit's test for the two half sides first asked of each bit (the marks dilated by each
// once: every lined pixel's where the lines' widths do not follow the light). One thread's:
// a query may make a dilation.
class LineEdgeWindow {
public:
    // cellAt(x, y) -> const LineCell& for every pixel of the window (image coordinates);
    // pairsAt(x, y) -> the cell's two pairs in a LinePairCache (LinePairCache::at), or
    // null where the cell has none (its pairs are then made here).
    template <class CellAt>
    void build(int x0, int y0, int w, int h, CellAt&& cellAt) {
        build(x0, y0, w, h, cellAt, [](int, int) -> std::atomic<uint8_t>* { return nullptr; });
    }
    template <class CellAt, class PairsAt>
    void build(int x0, int y0, int w, int h, CellAt&& cellAt, PairsAt&& pairsAt) {
        std::vector<const LineCell*> cells(static_cast<size_t>(w) * h);
        std::vector<std::atomic<uint8_t>*> pairs(cells.size());
        for (int j = 0, n = 0; j < h; ++j)
            for (int i = 0; i < w; ++i, ++n) {
                cells[n] = &cellAt(x0 + i, y0 + j);
                pairs[n] = pairsAt(x0 + i, y0 + j);
            }
        buildRows(x0, y0, w, h, cells.data(), pairs.data());
    }
    // The same from the window's cells and their pairs (LinePairCache::at, or null), row by
    // row, w * h each.
    void buildRows(int x0, int y0, int w, int h, const LineCell* const* cells, std::atomic<uint8_t>* const* pairs);

    // Any mark with one of `bits` within `half` pixels (a square, clipped to the
    // window) of pixel (x, y).
    bool anyMarkWithin(int x, int y, int half, unsigned bits = kMayProfile | kMayOther) const {
        const int i = x - x0_, j = y - y0_;
        if (static_cast<unsigned>(i) < static_cast<unsigned>(w_) &&
            static_cast<unsigned>(j) < static_cast<unsigned>(h_) && half >= 0)
            return ((bits & kMayProfile) && markNear(0, i, j, half)) || ((bits & kMayOther) && markNear(1, i, j, half));
        return ((bits & kMayProfile) && rowsWithin(0, i, j, half)) || ((bits & kMayOther) && rowsWithin(1, i, j, half));
    }
    // Calls f(x) for every pixel x of [xa, xb] on row y that has a kMayProfile mark within
    // halfProfile or a kMayOther mark within halfOther (a half side < 0: none looked for),
    // as anyMarkWithin finds them, left to right, a word of the dilated marks at a time: with halves at
    // least every pixel's own, the pixels lineKindsNear finds anything at, and some more.
    template <class F>
    void forPixelsNear(int y, int xa, int xb, int halfProfile, int halfOther, F&& f) const {
        auto asked = [&](int from, int to) {  // pixels outside the window: each one's queries
            for (int x = from; x <= to; ++x)
                if ((halfProfile >= 0 && anyMarkWithin(x, y, halfProfile, kMayProfile)) ||
                    (halfOther >= 0 && anyMarkWithin(x, y, halfOther, kMayOther)))
                    f(x);
        };
        const int j = y - y0_;
        if (j < 0 || j >= h_) return asked(xa, xb);
        asked(xa, std::min(xb, x0_ - 1));
        const int a = std::max(xa, x0_) - x0_, b = std::min(xb, x0_ + w_ - 1) - x0_;  // the window's part
        if (a <= b) {
            const uint64_t* p = halfProfile >= 0 ? dilated(0, halfProfile) + static_cast<size_t>(j) * words_ : nullptr;
            const uint64_t* o = halfOther >= 0 ? dilated(1, halfOther) + static_cast<size_t>(j) * words_ : nullptr;
            for (int q = a >> 6; q <= b >> 6; ++q) {
                uint64_t m = ((p != nullptr ? p[q] : 0u) | (o != nullptr ? o[q] : 0u)) & wordBits(q, a, b + 1);
                for (; m != 0; m &= m - 1) f(x0_ + q * 64 + __builtin_ctzll(m));
            }
        }
        asked(std::max(xa, x0_ + w_), xb);
    }
    int marked() const;  // how many cells are marked
    // lineEdgeBetween's bits of the pair from (x, y) to its right neighbour (dir 0)
    // or to the one below it (dir 1); 0 outside the window.
    unsigned pair(int x, int y, int dir) const {
        const int i = x - x0_, j = y - y0_;
        if (i < 0 || j < 0 || i >= w_ || j >= h_) return 0;
        return (pairs_[static_cast<size_t>(j) * w_ + i] >> (2 * dir)) & 3u;
    }
    // The marked sides of the square of cells (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1) of
    // the window (0 <= i < w - 1, 0 <= j < h - 1, unchecked): bit k for the side from corner k
    // to corner k + 1 (top, right, bottom, left).
    unsigned squareIn(int i, int j) const {
        const size_t n = static_cast<size_t>(j) * w_ + i;
        return ((pairs_[n] & 3u) != 0) | (((pairs_[n + 1] >> 2) != 0) << 1) | (((pairs_[n + w_] & 3u) != 0) << 2) |
               (((pairs_[n] >> 2) != 0) << 3);
    }

    // whether this is the window [x0, x0 + w) x [y0, y0 + h)
    bool is(int x0, int y0, int w, int h) const { return x0 == x0_ && y0 == y0_ && w == w_ && h == h_; }

private:
    // where row j's marks of bit k (0: kMayProfile, 1: kMayOther) start in bits_, words_ words
    size_t markRow(int k, int j) const { return (static_cast<size_t>(j) * 2 + k) * words_; }
    void mark(int i, int j, unsigned m) {
        const uint64_t b = uint64_t{1} << (i & 63);
        if (m & kMayProfile) bits_[markRow(0, j) + (i >> 6)] |= b;
        if (m & kMayOther) bits_[markRow(1, j) + (i >> 6)] |= b;
    }
    // anyMarkWithin of bit k's marks, by the rows (window coordinates)
    bool rowsWithin(int k, int i, int j, int half) const;
    // anyMarkWithin of bit k's marks at cell (i, j) of the window, half >= 0: through near_[k],
    // bit k's marks dilated by the first two halves asked
    bool markNear(int k, int i, int j, int half) const {
        if (const uint64_t* rows = nearSlot(k, half))
            return (rows[static_cast<size_t>(j) * words_ + (i >> 6)] >> (i & 63)) & 1u;
        return rowsWithin(k, i, j, half);
    }
    // Bit k's marks dilated by `half` (>= 0), row by row, from the slot of near_[k] that holds
    // them, made in a free one; null where both slots hold other halves.
    const uint64_t* nearSlot(int k, int half) const {
        for (Near& n : near_[k]) {
            if (n.half == half) return n.rows.data();
            if (n.half < 0) {
                n.half = half;
                dilate(n.rows, k, half);
                return n.rows.data();
            }
        }
        return nullptr;
    }
    // The same, made afresh where both slots are taken (held by the window's scratch).
    const uint64_t* dilated(int k, int half) const;
    void dilate(std::vector<uint64_t>& rows, int k, int half) const;
    // word q's bits of [lo, hi) (lo < hi), as a mask of that word
    static uint64_t wordBits(int q, int lo, int hi) {
        const int a = std::max(lo, q * 64) - q * 64, b = std::min(hi, q * 64 + 64) - q * 64;
        return b - a >= 64 ? ~uint64_t{0} : ((uint64_t{1} << (b - a)) - 1u) << a;
    }
    static void setBits(uint64_t* row, int lo, int hi);  // sets bits [lo, hi) of a row of words
    int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0, words_ = 0;
    std::vector<uint8_t> pairs_;   // per cell: its right pair's bits, and its lower pair's << 2
    std::vector<uint64_t> bits_;   // each row's marks of each bit (markRow)
    // bit k's marks dilated by a square of half side `half` (-1: not made), row by row; made
    // by the first queries (a window is one thread's)
    struct Near {
        int half = -1;
        std::vector<uint64_t> rows;
    };
    mutable Near near_[2][2];
    mutable std::vector<uint64_t> scratch_[2];  // each bit's third half's dilation, for dilated()
};

// How far from a pixel (a square's half side) a marked cell may lie for the pixel to
// get a line of reach R pixels: the stencil's ring of radius R draws a line only where
// one of its samples lies across the edge, nearer than R, and a marked cell lies within
// a pixel of it.
inline int lineReachHalf(double reach) {
    // floor: the conversion truncates a reach >= 0 (std::floor takes some 20 instructions without SSE4.1)
    return reach >= 0.0 ? static_cast<int>(reach + 1.0) : static_cast<int>(std::floor(reach + 1.0));
}

// The kinds of line (drawLines' kinds: bit k for LineKind k) whose edges may be near
// pixel (x, y) of the window, whose cell is c: the profile where a kMayProfile mark lies
// within the square of its reach (lineReachHalf), inner and boundary lines where a
// kMayOther mark lies within theirs. 0: no line is near, and the pixel keeps its colour.
inline unsigned lineKindsNear(const LineEdgeWindow& window, const LineCell& c, int x, int y) {
    unsigned kinds = 0;
    if (c.reachProfile > 0.0f && window.anyMarkWithin(x, y, lineReachHalf(c.reachProfile), kMayProfile))
        kinds |= 1u << static_cast<int>(LineKind::Profile);
    if (c.reachOther > 0.0f && window.anyMarkWithin(x, y, lineReachHalf(c.reachOther), kMayOther))
        kinds |= (1u << static_cast<int>(LineKind::Inner)) | (1u << static_cast<int>(LineKind::Boundary));
    return kinds;
}

// Where an edge crosses a marked pair of neighbouring cells a and b, as t in (0, 1)
// from a's pixel centre to b's. An inner or a boundary line between two hits whose
// normals are known (a crease, or two objects meeting) lies where the two tangent
// planes meet. A smooth surface's profile (its nearer cell seen nearly edge-on, its
// normal turning toward the view's right angle) lies where (n . d)^2, linear across a
// silhouette, reaches 0, extrapolated from the nearer cell and its neighbour on the far
// side of it from the pair (beforeA, before a; afterB, after b; null where there is
// none). No ray is traced for these. Any other profile, or a pair whose normals are not
// both known, is found by bisection: kLineCrossingSteps camera rays through points
// between the two pixels (trace(t) gives the cell there), each deciding which side the
// point is on (the side of a: the same surface as a, continuous with it); t is the last
// interval's middle, within 1 / 2^(steps + 1) of a pixel.
constexpr int kLineCrossingSteps = 3;
double lineCrossing(const LineCell& a, const LineCell& b, unsigned bits,
                    const std::function<void(double t, LineCell& cell)>& trace, const LineCell* beforeA = nullptr,
                    const LineCell* afterB = nullptr);
// Whether cell s is on a's side of an edge: both miss, or s is the same object's
// surface as a, continuous with a's tangent plane (classify flags no profile).
bool lineSameSide(const LineCell& a, const LineCell& s);

// A window's crossings (lineCrossing), each found once, when a stencil sample first
// needs it. traceCell(x, y, cell) traces the camera ray through image point (x, y)
// (pixel centres at whole coordinates) and fills its cell as for a pixel.
// How one edge parts a square of four cells (LineCellView::sample): the edge's crossings
// on the square's two marked sides (square coordinates, corner 0 at (0, 0), corner 2 at
// (1, 1)) and the corners on the positive side of the segment between them.
struct LineSplit {
    float u[2] = {0.0f, 0.0f}, v[2] = {0.0f, 0.0f};
    uint8_t positive = 0;  // bit k: corner k
    int8_t state = 0;      // 0: not made yet; 1: one edge; -1: the square's samples are traced
};

class LineCrossings {
public:
    using TraceCell = std::function<void(double x, double y, LineCell& cell)>;
    void reset(int x0, int y0, int w, int h, TraceCell traceCell);
    // The crossing of the pair from (x, y) to its right (dir 0) or lower (dir 1)
    // neighbour, cells a and b, with lineEdgeBetween's bits.
    double at(int x, int y, int dir, const LineCell& a, const LineCell& b, unsigned bits,
              const LineCell* beforeA = nullptr, const LineCell* afterB = nullptr);
    int found() const { return found_; }  // crossings found so far
    // The split of the square whose top left cell is (x, y), made by its first sample.
    LineSplit& split(int x, int y) {
        if (splits_.empty()) allocate();
        return splits_[static_cast<size_t>(y - y0_) * w_ + (x - x0_)];
    }

private:
    void allocate();  // the window's crossings and splits, unmade: at the first asked (most windows ask none)
    int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0, found_ = 0;
    std::vector<float> t_;  // two per cell, negative: not found yet
    std::vector<LineSplit> splits_;
    TraceCell trace_;
};

// The cells around one pixel, for its stencil: a stencil sample offset across the
// pixel's ray by `lateral` (world units) lands at that offset on the image (lateral
// over the pixel's footprint, along the camera's right and up), in the square of four
// pixel centres around it. Where no pair of those four cells is marked, nothing starts
// between the sample and the nearest of them, whose hit stands for the sample's.
// Where two of the square's sides are marked (one edge through it), the edge runs
// between their crossings (LineCrossings): the nearest cell on the sample's side
// stands for it. Elsewhere (an edge's corner or end, a surface whose normal the cells
// do not know, the window's rim) sample() gives null and the renderer traces the ray.
struct LineCellView {
    const LineCell* const* cells = nullptr;  // the window's cells, row by row
    int x0 = 0, y0 = 0, w = 0, h = 0;        // the window (image pixels)
    const LineEdgeWindow* marks = nullptr;   // the same window's marks (usable())
    LineCrossings* crossings = nullptr;      // null: a square with a marked pair is traced
    int x = 0, y = 0;                        // the pixel
    Vec3 right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0};  // unit; image rows grow downward
    // the kinds of line (drawLines' kinds) whose edges the window marks within the
    // pixel's reach of each (lineKindsNear)
    unsigned kinds = kAllLineKinds;

    const LineHit* sample(const Vec3& lateral, double pixelWorld) const;
    // Whether the view can give samples: its cells, and marks of the same window.
    bool usable() const { return cells != nullptr && marks != nullptr && marks->is(x0, y0, w, h); }
    // The cell that stands for the sample at `lateral` (sample() gives its hit), or null;
    // inv is 1 / the pixel's footprint. The view is usable().
    const LineCell* sampleCell(const Vec3& lateral, double inv) const {
        return cellIn(x - x0 + glm::dot(lateral, right) * inv, y - y0 - glm::dot(lateral, up) * inv, w - 1, h - 1);
    }
    // The same for the sample that lands at (fx, fy) of the window (the image point less
    // (x0, y0); pixel centres at whole coordinates); wLast, hLast are w - 1, h - 1.
    const LineCell* cellIn(double fx, double fy, double wLast, double hLast) const {
        if (!(fx >= 0.0 && fy >= 0.0 && fx < wLast && fy < hLast)) return nullptr;  // NaN too
        const int i = static_cast<int>(fx), j = static_cast<int>(fy);  // floor: both >= 0
        const double u = fx - i, v = fy - j;
        const unsigned sides = marks->squareIn(i, j);
        if (sides != 0) return sampleAcross(x0 + i, y0 + j, u, v, sides);
        // no edge in the square: the corner of the sample's quarter
        return standIn(cells[static_cast<size_t>(j + (v < 0.5 ? 0 : 1)) * w + (i + (u < 0.5 ? 0 : 1))]);
    }

private:
    // A cell that stands for a sample: null for a surface without lines (its normal is unknown).
    static const LineCell* standIn(const LineCell* c) { return c->hit.hit && !c->hasNormal ? nullptr : c; }
    // sampleCell in a square with marked sides (square coordinates u, v)
    const LineCell* sampleAcross(int i0, int j0, double u, double v, unsigned sides) const;
};

// A stencil ray's tracer for drawLinesInView, as drawLines' tracer: the hit of the ray,
// valid until the next call. of(f) wraps a callable f (kept by reference).
struct LineStencilTracer {
    const void* ctx = nullptr;
    const LineHit& (*fn)(const void* ctx, const StencilRay& ray) = nullptr;
    const LineHit& operator()(const StencilRay& ray) const { return fn(ctx, ray); }
    template <class F>
    static LineStencilTracer of(const F& f) {
        return {&f, [](const void* c, const StencilRay& ray) -> const LineHit& { return (*static_cast<const F*>(c))(ray); }};
    }
};

// drawLines with a view: its samples from the view's cells where they can be
// (LineCellView::sample), the others traced (trace), only the kinds the view finds
// near (kinds). The same lines as drawLines with a tracer that asks sample() first, in
// fewer instructions: a sample's image point comes from the ring frame's two axes,
// projected once a pixel (the same point up to rounding), and a cell's hit is classified
// with its unit normal toward the eye, which the cell keeps (facing). Out of line
// (line_cells.cpp), so that a renderer's unit does not grow by its inlined rings.
Rgb drawLinesInView(const LineStyle& style, const LineHit& centre, const Vec3& direction, double centreDepth,
                    const Rgb& light, double pixelWorld, double imageWidth, const LineCellView& view,
                    LineStencilTracer trace, double mask = 1.0);

// Which blocks of a render's grid may be finished, and when. A block is rendered
// (its cells kept), then finished (its lines decided) once it and every block around
// it (within `radius` blocks, in the grid) have their cells; then a block's cells may
// be freed once it and every block around it are finished. Thread-safe; the caller
// keeps the blocks' data.
class LineBlockGate {
public:
    enum class State : uint8_t { Pending, Rendered, Claimed, Finished };
    LineBlockGate(int blocksX, int blocksY, int radius = 1);

    int blocksX() const { return bx_; }
    int blocksY() const { return by_; }
    int radius() const { return r_; }
    // A worker starts taking blocks (before its first block).
    void enter();
    // Block b is rendered: the blocks now ready to finish (b and its neighbours),
    // claimed for the caller.
    std::vector<int> rendered(int b);
    // Block b is finished: the blocks whose cells nobody needs any more.
    std::vector<int> finished(int b);
    // A worker has no more blocks to take. The last one out gets every rendered
    // block still waiting (a neighbour that is never rendered: outside a partial
    // render, or done in an earlier run), claimed; their missing cells are traced.
    std::vector<int> leave();
    State state(int b) const;

private:
    bool readyLocked(int b) const;
    bool releasableLocked(int b) const;
    // Calls f(n) for every block n within radius() of b in the grid, b included,
    // until f returns false; whether it went through them all.
    template <class F>
    bool everyAround(int b, F&& f) const {
        const int x = b % bx_, y = b / bx_;
        for (int j = std::max(0, y - r_); j <= std::min(by_ - 1, y + r_); ++j)
            for (int i = std::max(0, x - r_); i <= std::min(bx_ - 1, x + r_); ++i)
                if (!f(j * bx_ + i)) return false;
        return true;
    }
    mutable std::mutex m_;
    int bx_, by_, r_;
    int workers_ = 0;
    std::vector<State> state_;
};

}  // namespace qmap
