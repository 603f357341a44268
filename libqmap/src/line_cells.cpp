// Feature lines found in image space (line_cells.h): the cells' edge test, the
// window's marks and the block gate.
#include <qmap/line_cells.h>

#include <qmap/detail/inline.h>  // QMAP_LAMBDA_INLINE, QMAP_ALWAYS_INLINE, QMAP_NOINLINE

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace qmap {

namespace {
constexpr double kCellPi = 3.14159265358979323846;
constexpr double kCellGrazing = 0.05;  // |cos| of the angle between a cell's ray and its normal
}

namespace {
// The reaches and the pair angle's cos of the thread's last cell, kept: they depend only
// on the style (its serial), the image's width, whether the Q-mapped lines are out here,
// and, where a width adapts to the light, I; neighbouring cells mostly have the same.
struct LastStyle {
    uint64_t serial = 0;
    double I = 0.0, imageWidth = 0.0;
    bool out = false;
    float profile = 0.0f, other = 0.0f, cosPair = 1.0f;
};
thread_local LastStyle lastStyle;

QMAP_NOINLINE void makeLastStyle(const LineStyle& style, double I, double imageWidth, bool out) {
    LastStyle& last = lastStyle;
    double profile = style.radiusPixels(LineKind::Profile, I, imageWidth);
    const double inner = style.radiusPixels(LineKind::Inner, I, imageWidth);
    double other = std::max(inner, style.radiusPixels(LineKind::Boundary, I, imageWidth));
    if (out) profile = other = 0.0;
    const double reach = std::max(profile, other);  // the widest kind's
    const double angle = style.params().creaseAngle * kCellPi / 180.0;
    // the inner line's own reach (as wide as the boundary's or narrower) over which it turns
    const double pair = angle / (std::max(reach, inner) + 1.0);
    last.serial = style.serial(), last.I = I, last.imageWidth = imageWidth, last.out = out;
    last.profile = static_cast<float>(profile), last.other = static_cast<float>(other);
    last.cosPair = static_cast<float>(std::cos(pair));
}

QMAP_ALWAYS_INLINE void recordStyle(LineCell& cell, const LineStyle& style, double I, double imageWidth, double mask) {
    const bool out = !(mask > 0.0);  // Q-mapped lines out here: nothing is drawn at this pixel
    const LastStyle& last = lastStyle;
    if (style.serial() != last.serial || imageWidth != last.imageWidth || out != last.out ||
        (style.widthsAdapt() && !(I == last.I)))
        makeLastStyle(style, I, imageWidth, out);
    if (cell.lined) {  // a second layer of the same texture: the wider reaches, the finer angle
        cell.reachProfile = std::max(cell.reachProfile, last.profile);
        cell.reachOther = std::max(cell.reachOther, last.other);
        cell.cosPair = std::max(cell.cosPair, last.cosPair);
    } else {
        cell.reachProfile = last.profile;
        cell.reachOther = last.other;
        cell.cosPair = last.cosPair;
    }
    cell.lined = true;
}

QMAP_ALWAYS_INLINE void recordNormal(LineCell& cell, const Vec3& normal) {
    cell.hit.normal = normal;
    cell.hasNormal = true;
    const double l = glm::length(normal);
    cell.unitFacing = l > 0.0;
    const Vec3 u = l > 0.0 ? normal / l : -cell.direction;
    cell.facing = glm::dot(u, cell.direction) > 0.0 ? -u : u;
}
}  // namespace

void recordLineStyle(LineCell& cell, const LineStyle& style, double I, double imageWidth, double mask) {
    recordStyle(cell, style, I, imageWidth, mask);
}

void setLineNormal(LineCell& cell, const Vec3& normal) { recordNormal(cell, normal); }

void recordLineHit(LineCell& cell, const Vec3& normal, const LineStyle& style, const Rgb& light, double imageWidth,
                   double mask) {
    recordNormal(cell, normal);
    recordStyle(cell, style, intensity(light), imageWidth, mask);
    cell.style = &style;
    cell.light = light;
    cell.mask = mask;
    cell.imageWidth = imageWidth;
    cell.records++;
}

unsigned detail::lineEdgeClassified(const LineCell& a, const LineCell& b, double cosPair) {
    const LineFlags fa = classify(a.hit, b.hit, a.direction, a.pixelWorld, cosPair);
    const LineFlags fb = classify(b.hit, a.hit, b.direction, b.pixelWorld, cosPair);
    unsigned m = 0;
    if (fa.profile || fb.profile) m |= kMayProfile;
    if (fa.inner || fb.inner || fa.boundary || fb.boundary) m |= kMayOther;
    // two objects: a boundary at one depth, or a profile over the farther one (the nearer side's)
    if (a.hit.object != b.hit.object && m == 0) m = kMayProfile;
    return m;
}

bool lineSameSide(const LineCell& a, const LineCell& s) {
    if (a.hit.hit != s.hit.hit) return false;
    if (!a.hit.hit) return true;  // background on both
    if (a.hit.object != s.hit.object) return false;
    // continuous: neither is a profile over the other (classify flags the nearer side only)
    return !classify(a.hit, s.hit, a.direction, a.pixelWorld, -2.0).profile &&
           !classify(s.hit, a.hit, a.direction, a.pixelWorld, -2.0).profile;
}

namespace {
// The silhouette of the smooth surface of hit h, at x pixels from h toward the pair's
// other cell: (n . d)^2 falls to 0 there, linearly across a pixel or two (a sphere of
// 80 px: within 0.01 px), from h's value and `behind`'s, a pixel the other way.
bool silhouetteByNormals(const LineCell& h, const LineCell* behind, double& x) {
    if (behind == nullptr || !h.hit.hit || !h.hasNormal || !behind->hit.hit || !behind->hasNormal ||
        !lineSameSide(h, *behind))
        return false;
    const double ch = glm::dot(h.facing, h.direction), cb = glm::dot(behind->facing, behind->direction);
    const double qh = ch * ch, k = cb * cb - qh;
    if (!(qh < 0.25) || !(k > 1e-9)) return false;  // not seen nearly edge-on, or not turning away
    if (!(std::fabs(behind->depth - h.depth) <= 0.1 * h.depth)) return false;  // receding: a plane's horizon
    x = qh / k;
    return x > 0.0 && x < 1.0;
}
}  // namespace

double lineCrossing(const LineCell& a, const LineCell& b, unsigned bits,
                    const std::function<void(double t, LineCell& cell)>& trace, const LineCell* beforeA,
                    const LineCell* afterB) {
    if (bits == kMayOther && a.hit.hit && b.hit.hit && a.hasNormal && b.hasNormal) {
        // A crease or two objects meeting: where the tangent planes meet, from each point's
        // distance to the other's plane along the ray (linear across the pair).
        const double ca = std::fabs(glm::dot(a.facing, a.direction)), cb = std::fabs(glm::dot(b.facing, b.direction));
        const double ea = std::fabs(glm::dot(a.hit.point - b.hit.point, b.facing)) / std::fmax(cb, 1e-6);
        const double eb = std::fabs(glm::dot(b.hit.point - a.hit.point, a.facing)) / std::fmax(ca, 1e-6);
        const double t = ea + eb > 0.0 ? ea / (ea + eb) : 0.5;
        return std::clamp(t, 1.0 / 64.0, 63.0 / 64.0);
    }
    if ((bits & kMayProfile) && (a.hit.hit || b.hit.hit)) {
        // the nearer side's silhouette, where its normals say (a miss is the farther side)
        const bool aNearer = !b.hit.hit || (a.hit.hit && glm::dot(b.hit.point - a.hit.point, a.direction) > 0.0);
        double x = 0.0;
        if (aNearer ? silhouetteByNormals(a, beforeA, x) : silhouetteByNormals(b, afterB, x))
            return std::clamp(aNearer ? x : 1.0 - x, 1.0 / 64.0, 63.0 / 64.0);
    }
    double lo = 0.0, hi = 1.0;
    LineCell s;
    for (int i = 0; i < kLineCrossingSteps; ++i) {
        const double mid = 0.5 * (lo + hi);
        s = LineCell();
        trace(mid, s);
        (lineSameSide(a, s) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

void LineCrossings::reset(int x0, int y0, int w, int h, TraceCell traceCell) {
    x0_ = x0, y0_ = y0, w_ = w, h_ = h, found_ = 0;
    t_.clear();
    splits_.clear();
    trace_ = std::move(traceCell);
}

void LineCrossings::allocate() {
    t_.assign(static_cast<size_t>(w_) * h_ * 2, -1.0f);
    splits_.assign(static_cast<size_t>(w_) * h_, LineSplit());
}

double LineCrossings::at(int x, int y, int dir, const LineCell& a, const LineCell& b, unsigned bits,
                         const LineCell* beforeA, const LineCell* afterB) {
    const int i = x - x0_, j = y - y0_;
    if (i < 0 || j < 0 || i >= w_ || j >= h_ || !trace_) return 0.5;
    if (t_.empty()) allocate();
    float& t = t_[(static_cast<size_t>(j) * w_ + i) * 2 + dir];
    if (t < 0.0f) {
        t = static_cast<float>(lineCrossing(a, b, bits, [&](double u, LineCell& c) {
            trace_(x + (dir == 0 ? u : 0.0), y + (dir == 1 ? u : 0.0), c);
        }, beforeA, afterB));
        ++found_;
    }
    return t;
}

namespace {
const double kCornerU[4] = {0.0, 1.0, 1.0, 0.0}, kCornerV[4] = {0.0, 0.0, 1.0, 1.0};

// A square's split: where the edge crosses its two marked sides (`sides`' bits), and which
// corners lie on either side of the segment between; state -1 where the segment does not
// part the corners as the marked sides do (the square is not one edge's), where a corner's
// normal or depth is unknown, or where a corner is a surface seen edge-on whose hits recede
// fast around it (a floor near its horizon: the stencil's rays, parallel to the pixel's,
// see it otherwise than the camera rays the crossings come from).
void makeSplit(LineSplit& sp, const LineCell* const corner[4], unsigned sides, const LineEdgeWindow& marks,
               LineCrossings& crossings, const LineCellView& view, int i0, int j0) {
    sp.state = -1;
    // the cell `step` pixels from (x, y) in direction dir (0: along the row), null off the window
    auto beyond = [&](int x, int y, int dir, int step) -> const LineCell* {
        const int bx = x + (dir == 0 ? step : 0), by = y + (dir == 1 ? step : 0);
        if (bx < view.x0 || by < view.y0 || bx >= view.x0 + view.w || by >= view.y0 + view.h) return nullptr;
        return view.cells[static_cast<size_t>(by - view.y0) * view.w + (bx - view.x0)];
    };
    // a surface seen edge-on whose hits recede fast around it (a floor near its horizon, not
    // a sphere's rim)
    for (int k = 0; k < 4; ++k) {
        const LineCell& c = *corner[k];
        if (!c.hit.hit) continue;
        if (!c.hasNormal || !(c.depth > 0.0)) return;  // unknown: traced
        if (!(std::fabs(glm::dot(c.facing, c.direction)) < kCellGrazing)) continue;
        const int cx = i0 + (k == 1 || k == 2), cy = j0 + (k >= 2);
        for (int n = 0; n < 4; ++n)
            if (const LineCell* o = beyond(cx, cy, n % 2, n < 2 ? -1 : 1))
                if (o->hit.hit && !(std::fabs(o->depth - c.depth) <= 0.1 * c.depth)) return;
    }
    int m = 0;
    for (int k = 0; k < 4; ++k) {
        if (!((sides >> k) & 1u)) continue;
        // the pair runs from its upper or left cell to the other: corners 0->1, 1->2, 3->2, 0->3
        const int from = k == 2 ? 3 : (k == 3 ? 0 : k), to = k == 2 ? 2 : (k == 3 ? 3 : k + 1);
        const int fx = i0 + (from == 1 || from == 2), fy = j0 + (from >= 2), dir = k % 2;
        const double t = crossings.at(fx, fy, dir, *corner[from], *corner[to], marks.pair(fx, fy, dir),
                                      beyond(fx, fy, dir, -1), beyond(fx, fy, dir, 2));
        sp.u[m] = static_cast<float>(kCornerU[from] + t * (kCornerU[to] - kCornerU[from]));
        sp.v[m] = static_cast<float>(kCornerV[from] + t * (kCornerV[to] - kCornerV[from]));
        ++m;
    }
    int group = 0;  // corner k's group flips across each marked side on the way round
    unsigned inGroup = 1u;  // corner 0's group
    for (int k = 1; k < 4; ++k) {
        group ^= (sides >> (k - 1)) & 1u;
        if (group == 0) inGroup |= 1u << k;
    }
    sp.positive = 0;
    for (int k = 0; k < 4; ++k) {
        const double a = (sp.u[1] - sp.u[0]) * (kCornerV[k] - sp.v[0]) - (sp.v[1] - sp.v[0]) * (kCornerU[k] - sp.u[0]);
        if (a == 0.0) return;  // a crossing at a corner
        if (a > 0.0) sp.positive |= static_cast<uint8_t>(1u << k);
    }
    if (sp.positive != inGroup && sp.positive != (~inGroup & 15u)) return;
    sp.state = 1;
}
}  // namespace

const LineHit* LineCellView::sample(const Vec3& lateral, double pixelWorld) const {
    if (!usable() || !(pixelWorld > 0.0)) return nullptr;
    const LineCell* c = sampleCell(lateral, 1.0 / pixelWorld);
    return c == nullptr ? nullptr : &c->hit;
}

const LineCell* LineCellView::sampleAcross(int i0, int j0, double u, double v, unsigned sides) const {
    const LineCell* const* row = cells + static_cast<size_t>(j0 - y0) * w + (i0 - x0);
    const int nearest = u < 0.5 ? (v < 0.5 ? 0 : 3) : (v < 0.5 ? 1 : 2);  // the corner of the sample's quarter
    // one edge through the square (two marked sides): the nearest corner on the sample's side
    if (crossings == nullptr || (sides != 3u && sides != 5u && sides != 6u && sides != 9u && sides != 10u && sides != 12u))
        return nullptr;
    const LineCell* const corner[4] = {row[0], row[1], row[w + 1], row[w]};
    LineSplit& sp = crossings->split(i0, j0);
    if (sp.state == 0) makeSplit(sp, corner, sides, *marks, *crossings, *this, i0, j0);
    if (sp.state < 0) return nullptr;
    const double a = (sp.u[1] - sp.u[0]) * (v - sp.v[0]) - (sp.v[1] - sp.v[0]) * (u - sp.u[0]);
    if (a == 0.0) return nullptr;  // on the edge
    const unsigned side = a > 0.0 ? sp.positive : (~sp.positive & 15u);
    // the quarter's corner is the nearest of all, strictly off the quarters' borders
    if (((side >> nearest) & 1u) && u != 0.5 && v != 0.5) return standIn(corner[nearest]);
    int best = -1;
    double bestD = 0.0;
    for (int k = 0; k < 4; ++k) {
        if (!((side >> k) & 1u)) continue;
        const double d = (kCornerU[k] - u) * (kCornerU[k] - u) + (kCornerV[k] - v) * (kCornerV[k] - v);
        if (best < 0 || d < bestD) best = k, bestD = d;
    }
    return best < 0 ? nullptr : standIn(corner[best]);
}

Rgb drawLinesInView(const LineStyle& style, const LineHit& centre, const Vec3& direction, double centreDepth,
                    const Rgb& light, double pixelWorld, double imageWidth, const LineCellView& view,
                    LineStencilTracer trace, double mask) {
    const LineClassifier classifyHit(style, centre, direction);
    const bool cells = view.usable() && pixelWorld > 0.0;
    const double inv = cells ? 1.0 / pixelWorld : 0.0;
    const RingFrame frame = ringFrame(direction);
    // The frame's axes on the window, in pixels a world unit: a sample at offset o * R
    // (o = c u + s v) lands at (px + R (c ur + s vr), py - R (c uu + s vu)), sampleCell's
    // projection. By value, so that each sample reads no capture through a pointer.
    struct Place {
        double ur, vr, uu, vu, px, py, wLast, hLast;
    };
    const Place at{glm::dot(frame.u, view.right) * inv, glm::dot(frame.v, view.right) * inv,
                   glm::dot(frame.u, view.up) * inv,    glm::dot(frame.v, view.up) * inv,
                   double(view.x - view.x0),            double(view.y - view.y0),
                   double(view.w - 1),                  double(view.h - 1)};
    return drawLinesBy(
        style, frame, light, pixelWorld, imageWidth,
        [&, at](const RingSample& sample, double R) QMAP_LAMBDA_INLINE {
            if (cells)
                if (const LineCell* c = view.cellIn(at.px + R * (sample.c * at.ur + sample.s * at.vr),
                                                    at.py - R * (sample.c * at.uu + sample.s * at.vu), at.wLast,
                                                    at.hLast)) {
                    if (!c->hit.hit) return classifyHit(c->hit, R);
                    // facing is the normal toward the cell's own ray, lineUnitToward(normal, d) turns it
                    // toward this one: the same vector unless the normal is 0 or at right angles to d
                    const double s = glm::dot(c->facing, direction);
                    if (s != 0.0 && c->unitFacing) return classifyHit(c->hit, s < 0.0 ? c->facing : -c->facing, R);
                    return classifyHit(c->hit, R);
                }
            const Vec3 offset = sample.offset();
            return classifyHit(trace(StencilRay(centre, direction, centreDepth, offset, R)), R);
        },
        mask, view.kinds);
}

void LineEdgeWindow::buildRows(int x0, int y0, int w, int h, const LineCell* const* cells,
                               std::atomic<uint8_t>* const* pairs) {
    x0_ = x0, y0_ = y0, w_ = w, h_ = h, words_ = (w + 63) / 64;
    pairs_.assign(static_cast<size_t>(w) * h, 0);
    bits_.assign(static_cast<size_t>(h) * 2 * words_, 0);
    for (auto& kind : near_)
        for (Near& n : kind) n.half = -1;
    for (int j = 0; j < h; ++j) {
        const LineCell* const* row = cells + static_cast<size_t>(j) * w;
        std::atomic<uint8_t>* const* rowPairs = pairs + static_cast<size_t>(j) * w;
        uint8_t* bits = &pairs_[static_cast<size_t>(j) * w];
        for (int i = 0; i < w; ++i) {
            const LineCell& c = *row[i];
            std::atomic<uint8_t>* const cached = (i + 1 < w || j + 1 < h) ? rowPairs[i] : nullptr;
            // the pair's bits, made once among the windows that share the cell's pairs
            auto between = [&](int dir, const LineCell& o) -> unsigned {
                if (cached == nullptr) return lineEdgeBetween(c, o);
                const uint8_t stored = cached[dir].load(std::memory_order_relaxed);
                if (stored != LinePairCache::kPairUnknown) return LinePairCache::bitsOf(stored);
                const unsigned m = lineEdgeBetween(c, o);
                cached[dir].store(LinePairCache::made(m), std::memory_order_relaxed);
                return m;
            };
            if (i + 1 < w)
                if (const unsigned m = between(0, *row[i + 1])) {
                    mark(i, j, m), mark(i + 1, j, m);
                    bits[i] |= static_cast<uint8_t>(m);
                }
            if (j + 1 < h)
                if (const unsigned m = between(1, *row[i + w])) {
                    mark(i, j, m), mark(i, j + 1, m);
                    bits[i] |= static_cast<uint8_t>(m << 2);
                }
        }
    }
}

void LineEdgeWindow::setBits(uint64_t* row, int lo, int hi) {
    for (int q = lo >> 6; q <= (hi - 1) >> 6; ++q) row[q] |= wordBits(q, lo, hi);
}

bool LineEdgeWindow::rowsWithin(int k, int i, int j, int half) const {
    const int i0 = std::max(0, i - half), i1 = std::min(w_, i + half + 1);
    const int j0 = std::max(0, j - half), j1 = std::min(h_, j + half + 1);
    if (i0 >= i1 || j0 >= j1) return false;
    for (int q = i0 >> 6; q <= (i1 - 1) >> 6; ++q) {
        const uint64_t want = wordBits(q, i0, i1);
        for (int t = j0; t < j1; ++t)
            if (bits_[markRow(k, t) + q] & want) return true;
    }
    return false;
}

const uint64_t* LineEdgeWindow::dilated(int k, int half) const {
    if (const uint64_t* rows = nearSlot(k, half)) return rows;
    dilate(scratch_[k], k, half);
    return scratch_[k].data();
}

void LineEdgeWindow::dilate(std::vector<uint64_t>& rows, int k, int half) const {
    rows.assign(static_cast<size_t>(h_) * words_, 0);
    std::vector<uint64_t> along(static_cast<size_t>(words_));  // one row's marks, dilated along it
    for (int j = 0; j < h_; ++j) {
        const uint64_t* row = &bits_[markRow(k, j)];
        bool any = false;
        std::fill(along.begin(), along.end(), uint64_t{0});
        for (int q = 0; q < words_; ++q)
            for (uint64_t m = row[q]; m != 0; m &= m - 1) {
                const int i = q * 64 + __builtin_ctzll(m);
                setBits(along.data(), std::max(0, i - half), std::min(w_, i + half + 1));
                any = true;
            }
        if (!any) continue;
        for (int t = std::max(0, j - half); t <= std::min(h_ - 1, j + half); ++t)
            for (int q = 0; q < words_; ++q) rows[static_cast<size_t>(t) * words_ + q] |= along[q];
    }
}

int LineEdgeWindow::marked() const {
    int n = 0;
    for (int j = 0; j < h_; ++j)
        for (int q = 0; q < words_; ++q)
            n += __builtin_popcountll(bits_[markRow(0, j) + q] | bits_[markRow(1, j) + q]);
    return n;
}

// ---- LineBlockGate -------------------------------------------------------------

LineBlockGate::LineBlockGate(int blocksX, int blocksY, int radius)
    : bx_(std::max(1, blocksX)),
      by_(std::max(1, blocksY)),
      r_(std::max(1, radius)),
      state_(static_cast<size_t>(bx_) * by_, State::Pending) {}

void LineBlockGate::enter() {
    std::lock_guard<std::mutex> lock(m_);
    ++workers_;
}

bool LineBlockGate::readyLocked(int b) const {
    return state_[b] == State::Rendered && everyAround(b, [&](int n) { return state_[n] != State::Pending; });
}

bool LineBlockGate::releasableLocked(int b) const {
    return state_[b] == State::Finished && everyAround(b, [&](int n) { return state_[n] == State::Finished; });
}

std::vector<int> LineBlockGate::rendered(int b) {
    std::vector<int> ready;
    std::lock_guard<std::mutex> lock(m_);
    if (b < 0 || b >= static_cast<int>(state_.size()) || state_[b] != State::Pending) return ready;
    state_[b] = State::Rendered;
    everyAround(b, [&](int n) {
        if (readyLocked(n)) {
            state_[n] = State::Claimed;
            ready.push_back(n);
        }
        return true;
    });
    return ready;
}

std::vector<int> LineBlockGate::finished(int b) {
    std::vector<int> done;
    std::lock_guard<std::mutex> lock(m_);
    if (b < 0 || b >= static_cast<int>(state_.size()) || state_[b] != State::Claimed) return done;
    state_[b] = State::Finished;
    everyAround(b, [&](int n) {
        if (releasableLocked(n)) done.push_back(n);
        return true;
    });
    return done;
}

std::vector<int> LineBlockGate::leave() {
    std::vector<int> rest;
    std::lock_guard<std::mutex> lock(m_);
    if (workers_ > 0) --workers_;
    if (workers_ > 0) return rest;
    for (size_t b = 0; b < state_.size(); ++b)
        if (state_[b] == State::Rendered) {
            state_[b] = State::Claimed;
            rest.push_back(static_cast<int>(b));
        }
    return rest;
}

LineBlockGate::State LineBlockGate::state(int b) const {
    std::lock_guard<std::mutex> lock(m_);
    return state_[b];
}

}  // namespace qmap
