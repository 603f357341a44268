// Feature lines found in image space (line_cells.h): the cells' edge test, the
// window's marks and the block gate.
#include <qmap/line_cells.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace qmap {

namespace {
constexpr double kCellPi = 3.14159265358979323846;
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
        cell.pairAngle = std::min(cell.pairAngle, static_cast<float>(pair));
    } else {
        cell.reachProfile = static_cast<float>(profile);
        cell.reachOther = static_cast<float>(other);
        cell.pairAngle = static_cast<float>(pair);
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
    double angle = 0.0;
    if (a.lined) angle = a.pairAngle;
    if (b.lined) angle = a.lined ? std::min<double>(angle, b.pairAngle) : b.pairAngle;
    const double cosPair = std::cos(angle);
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

const LineHit* LineCellView::sample(const Vec3& lateral, double pixelWorld) const {
    if (cells == nullptr || marks == nullptr || !(pixelWorld > 0.0)) return nullptr;
    const double dx = glm::dot(lateral, right) / pixelWorld, dy = -glm::dot(lateral, up) / pixelWorld;
    if (!std::isfinite(dx) || !std::isfinite(dy)) return nullptr;
    const int sx = x + static_cast<int>(std::lround(dx)), sy = y + static_cast<int>(std::lround(dy));
    if (sx - 1 < x0 || sy - 1 < y0 || sx + 1 >= x0 + w || sy + 1 >= y0 + h) return nullptr;
    if (marks->anyMarkWithin(sx, sy, 1)) return nullptr;  // an edge may lie between: trace it
    const LineCell& c = *cells[static_cast<size_t>(sy - y0) * w + (sx - x0)];
    if (c.hit.hit && !c.hasNormal) return nullptr;  // a surface without lines: its normal is unknown
    return &c.hit;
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
