// The pixel footprint at a shading point (filter on): each slab set's extent
// along its normal, shared by QMap::coverage's general path and
// detail::foldedCoverage.
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/qmap.h>  // ShadeInput

#include <cmath>

namespace qmap::detail {
QMAP_ISA_BEGIN

// The footprint is a square of edge W (ShadeInput::footprint) across the ray
// v, projected along v onto the surface's tangent plane. For a linear function
// of the point with gradient G, the sum of squares of its changes along the
// projected edges is W^2 |H|^2, H = G - n (G . v) / (n . v), whatever the
// square's roll about v; a box of that variance has width W |H|. So set s's
// footprint extent is f_s = W |H_s| with G_s = M^T m_s (d of Eq. 13). Face-on,
// |H_s| = |G_s| |n x m_s| (Eq. 10's factor). The squiggle's and the fracture
// rotation's own derivatives are left out (see docs/qmap-reference.md).
struct Footprint {
    double W;            // > 0 and finite (the caller checks)
    const Vec3 &n, &v;   // the normal and the ray, any lengths
    double nv;       // n . v, held to |n . v| >= 1e-6 |n| |v| (grazing rays)
    double nn, vv;   // n . n, v . v
    double nvLength; // |n| |v|
    bool faceOn;     // no usable direction: the ray is taken along n
    bool held;       // n . v was held

    explicit Footprint(const ShadeInput& in) : W(in.footprint), n(in.normal), v(in.direction) {
        nv = n.x * v.x + n.y * v.y + n.z * v.z;
        nn = n.x * n.x + n.y * n.y + n.z * n.z;
        vv = v.x * v.x + v.y * v.y + v.z * v.z;
        nvLength = std::sqrt(nn * vv);
        const double least = 1e-6 * nvLength;
        faceOn = !(least > 0.0) || !std::isfinite(least) || !std::isfinite(nv);
        held = !faceOn && !(std::fabs(nv) >= least);
        if (held) nv = nv < 0.0 ? -least : least;
    }

    // A bound on every set's f_s / 2 relative to |G_s|: f_s / 2 <= reach()
    // |G_s|. H is G through the oblique projector I - n v^T / (n . v), of
    // norm |n| |v| / |n . v| (a held n . v adds at most 1, by the triangle
    // inequality); face-on the projector is orthogonal, of norm 1. The margin
    // of 1e-6 is far above the few ulps the arithmetic of extent() can gain.
    // Only for vectors of ordinary length (every product normal); otherwise
    // +Inf, which rules out no edge.
    double reach() const {
        const bool ordinary = nn > 1e-100 && nn < 1e100 && (faceOn || (vv > 1e-100 && vv < 1e100));
        const double slope = faceOn ? 1.0 : nvLength / std::fabs(nv) + (held ? 1.0 : 0.0);
        const double r = 0.5 * W * slope * (1.0 + 1e-6);
        return ordinary && r > 1e-100 && r < 1e100 ? r : HUGE_VAL;
    }

    // f = W |H| for the gradient G = (gx, gy, gz); 0 when not finite. The
    // arithmetic of glm's dot and vector operators, in the same order.
    double extent(double gx, double gy, double gz) const {
        double hx = gx, hy = gy, hz = gz;
        if (!faceOn) {
            const double q = (gx * v.x + gy * v.y + gz * v.z) / nv;
            hx -= n.x * q, hy -= n.y * q, hz -= n.z * q;
        } else if (nn > 0.0 && std::isfinite(nn)) {
            const double q = (gx * n.x + gy * n.y + gz * n.z) / nn;
            hx -= n.x * q, hy -= n.y * q, hz -= n.z * q;
        }
        const double f = W * std::sqrt(hx * hx + hy * hy + hz * hz);
        return std::isfinite(f) ? f : 0.0;
    }

    // W |G_t|, G_t = G - n (G . n) / (n . n) the gradient of d within the
    // surface: the extent a footprint of width W would have with the
    // surface facing the ray; 0 when not finite. extent()'s face-on branch
    // computes the same, written out there, so that extent() stays one
    // function without a call.
    double tangentialExtent(double gx, double gy, double gz) const {
        double hx = gx, hy = gy, hz = gz;
        if (nn > 0.0 && std::isfinite(nn)) {
            const double q = (gx * n.x + gy * n.y + gz * n.z) / nn;
            hx -= n.x * q, hy -= n.y * q, hz -= n.z * q;
        }
        const double f = W * std::sqrt(hx * hx + hy * hy + hz * hz);
        return std::isfinite(f) ? f : 0.0;
    }
};

QMAP_ISA_END
}  // namespace qmap::detail
