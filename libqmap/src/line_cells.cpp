// Feature lines found in image space (line_cells.h): the cells' edge test, the
// window's marks and the block gate.
#include <qmap/line_cells.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace qmap {

namespace {
constexpr double kCellPi = 3.14159265358979323846;
constexpr double kCellGrazing = 0.05;  // |cos| of the angle between a cell's ray and its normal
}

void recordLineStyle(LineCell& cell, const LineStyle& style, double I, double imageWidth, double mask) {
    double profile = style.radiusPixels(LineKind::Profile, I, imageWidth);
    double other = std::max(style.radiusPixels(LineKind::Inner, I, imageWidth),
                            style.radiusPixels(LineKind::Boundary, I, imageWidth));
    if (!(mask > 0.0)) profile = other = 0.0;  // Q-mapped lines out here: nothing is drawn at this pixel
    const double reach = std::max(profile, other);  // the widest kind's
    const double angle = style.params().creaseAngle * kCellPi / 180.0;
    // the inner line's own reach (as wide as the boundary's or narrower) over which it turns
    const double pair = angle / (std::max(reach, style.radiusPixels(LineKind::Inner, I, imageWidth)) + 1.0);
    if (cell.lined) {  // a second layer of the same texture: the wider reaches, the finer angle
        cell.reachProfile = std::max(cell.reachProfile, static_cast<float>(profile));
        cell.reachOther = std::max(cell.reachOther, static_cast<float>(other));
        cell.cosPair = std::max(cell.cosPair, static_cast<float>(std::cos(pair)));
    } else {
        cell.reachProfile = static_cast<float>(profile);
        cell.reachOther = static_cast<float>(other);
        cell.cosPair = static_cast<float>(std::cos(pair));
    }
    cell.lined = true;
}

void setLineNormal(LineCell& cell, const Vec3& normal) {
    cell.hit.normal = normal;
    cell.hasNormal = true;
    const double l = glm::length(normal);
    const Vec3 u = l > 0.0 ? normal / l : -cell.direction;
    cell.facing = glm::dot(u, cell.direction) > 0.0 ? -u : u;
}

unsigned lineEdgeBetween(const LineCell& a, const LineCell& b) {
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
    // The common case first: one object, both tangent planes through both points (classify's
    // continuity) and the normals within the pair angle: nothing starts here.
    if (same) {
        const Vec3 diff = b.hit.point - a.hit.point;
        const double tol = kContinuity * std::fmin(a.pixelWorld, b.pixelWorld);
        if (std::fabs(glm::dot(diff, a.facing)) <= tol && std::fabs(glm::dot(diff, b.facing)) <= tol &&
            glm::dot(a.facing, b.facing) >= cosPair)
            return 0;
    }
    const LineFlags fa = classify(a.hit, b.hit, a.direction, a.pixelWorld, cosPair);
    const LineFlags fb = classify(b.hit, a.hit, b.direction, b.pixelWorld, cosPair);
    unsigned m = 0;
    if (fa.profile || fb.profile) m |= kMayProfile;
    if (fa.inner || fb.inner || fa.boundary || fb.boundary) m |= kMayOther;
    // two objects: a boundary at one depth, or a profile over the farther one (the nearer side's)
    if (!same && m == 0) m = kMayProfile;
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

double lineCrossing(const LineCell& a, const LineCell& b, unsigned bits,
                    const std::function<void(double t, LineCell& cell)>& trace) {
    if (bits == kMayOther && a.hit.hit && b.hit.hit && a.hasNormal && b.hasNormal) {
        // A crease or two objects meeting: where the tangent planes meet, from each point's
        // distance to the other's plane along the ray (linear across the pair).
        const double ca = std::fabs(glm::dot(a.facing, a.direction)), cb = std::fabs(glm::dot(b.facing, b.direction));
        const double ea = std::fabs(glm::dot(a.hit.point - b.hit.point, b.facing)) / std::fmax(cb, 1e-6);
        const double eb = std::fabs(glm::dot(b.hit.point - a.hit.point, a.facing)) / std::fmax(ca, 1e-6);
        const double t = ea + eb > 0.0 ? ea / (ea + eb) : 0.5;
        return std::clamp(t, 1.0 / 64.0, 63.0 / 64.0);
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
    t_.assign(static_cast<size_t>(w) * h * 2, -1.0f);
    trace_ = std::move(traceCell);
}

double LineCrossings::at(int x, int y, int dir, const LineCell& a, const LineCell& b, unsigned bits) {
    const int i = x - x0_, j = y - y0_;
    if (i < 0 || j < 0 || i >= w_ || j >= h_ || !trace_) return 0.5;
    float& t = t_[(static_cast<size_t>(j) * w_ + i) * 2 + dir];
    if (t < 0.0f) {
        t = static_cast<float>(lineCrossing(a, b, bits, [&](double u, LineCell& c) {
            trace_(x + (dir == 0 ? u : 0.0), y + (dir == 1 ? u : 0.0), c);
        }));
        ++found_;
    }
    return t;
}

const LineHit* LineCellView::sample(const Vec3& lateral, double pixelWorld) const {
    if (cells == nullptr || marks == nullptr || !(pixelWorld > 0.0)) return nullptr;
    const double dx = glm::dot(lateral, right) / pixelWorld, dy = -glm::dot(lateral, up) / pixelWorld;
    if (!std::isfinite(dx) || !std::isfinite(dy) || std::fabs(dx) > w || std::fabs(dy) > h) return nullptr;
    const double sx = x + dx, sy = y + dy;
    const int i0 = static_cast<int>(std::floor(sx)), j0 = static_cast<int>(std::floor(sy));
    if (i0 < x0 || j0 < y0 || i0 + 1 >= x0 + w || j0 + 1 >= y0 + h) return nullptr;
    const double u = sx - i0, v = sy - j0;
    // the square's corners, in order around it, and its sides: corner k to corner k + 1
    const int ci[4] = {i0, i0 + 1, i0 + 1, i0}, cj[4] = {j0, j0, j0 + 1, j0 + 1};
    const double cu[4] = {0.0, 1.0, 1.0, 0.0}, cv[4] = {0.0, 0.0, 1.0, 1.0};
    auto cell = [&](int k) -> const LineCell& { return *cells[static_cast<size_t>(cj[k] - y0) * w + (ci[k] - x0)]; };
    const unsigned side[4] = {marks->pair(i0, j0, 0), marks->pair(i0 + 1, j0, 1), marks->pair(i0, j0 + 1, 0),
                              marks->pair(i0, j0, 1)};
    const int n = (side[0] != 0) + (side[1] != 0) + (side[2] != 0) + (side[3] != 0);
    auto stand = [](const LineCell& c) -> const LineHit* {
        return c.hit.hit && !c.hasNormal ? nullptr : &c.hit;  // a surface without lines: its normal is unknown
    };
    if (n == 0) return stand(cell((u < 0.5 ? (v < 0.5 ? 0 : 3) : (v < 0.5 ? 1 : 2))));
    if (n != 2 || crossings == nullptr) return nullptr;
    // a surface seen edge-on (a floor near its horizon): the stencil's rays, parallel to the
    // pixel's, see it otherwise than the camera rays the crossings come from, so trace them
    for (int k = 0; k < 4; ++k) {
        const LineCell& c = cell(k);
        if (c.hit.hit && c.hasNormal && std::fabs(glm::dot(c.facing, c.direction)) < kCellGrazing) return nullptr;
    }
    // one edge through the square: the corners on either side, and the crossings on the two marked sides
    int group[4] = {0, 0, 0, 0};
    for (int k = 1; k < 4; ++k) group[k] = group[k - 1] ^ (side[k - 1] != 0 ? 1 : 0);
    double pu[2], pv[2];
    int m = 0;
    for (int k = 0; k < 4; ++k) {
        if (side[k] == 0) continue;
        // the pair runs from its upper or left cell to the other: corners 0->1, 1->2, 3->2, 0->3
        const int from = k == 2 ? 3 : (k == 3 ? 0 : k), to = k == 2 ? 2 : (k == 3 ? 3 : k + 1);
        const double t = crossings->at(ci[from], cj[from], k % 2, cell(from), cell(to), side[k]);
        pu[m] = cu[from] + t * (cu[to] - cu[from]);
        pv[m] = cv[from] + t * (cv[to] - cv[from]);
        ++m;
    }
    auto across = [&](double qu, double qv) { return (pu[1] - pu[0]) * (qv - pv[0]) - (pv[1] - pv[0]) * (qu - pu[0]); };
    const double s = across(u, v);
    if (s == 0.0) return nullptr;  // on the edge
    int best = -1;
    double bestD = 0.0;
    for (int k = 0; k < 4; ++k) {
        const double sk = across(cu[k], cv[k]);
        if (sk == 0.0 || (sk > 0.0) != (s > 0.0)) continue;  // the other side
        const double d = (cu[k] - u) * (cu[k] - u) + (cv[k] - v) * (cv[k] - v);
        if (best < 0 || d < bestD) best = k, bestD = d;
    }
    if (best < 0) return nullptr;
    for (int k = 0; k < 4; ++k) {  // the segment parts the corners as the marked sides do
        const double sk = across(cu[k], cv[k]);
        if (sk != 0.0 && ((sk > 0.0) == (s > 0.0)) != (group[k] == group[best])) return nullptr;
    }
    return stand(cell(best));
}

bool LineEdgeWindow::anyMarkWithin(int x, int y, int half, unsigned bits) const {
    const int i0 = std::max(0, x - half - x0_), i1 = std::min(w_, x + half + 1 - x0_);
    const int j0 = std::max(0, y - half - y0_), j1 = std::min(h_, y + half + 1 - y0_);
    if (i0 >= i1 || j0 >= j1) return false;
    for (int b = 0; b < 2; ++b) {
        if (!((bits >> b) & 1u)) continue;
        const std::vector<int32_t>& s = sums_[b];
        if (s[at(i1, j1)] - s[at(i0, j1)] - s[at(i1, j0)] + s[at(i0, j0)] > 0) return true;
    }
    return false;
}

int LineEdgeWindow::marked() const {
    int n = 0;
    for (uint8_t m : marks_) n += m != 0;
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
