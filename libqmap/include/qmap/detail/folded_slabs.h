// Not part of the API: the slab sets of a Q-map carried back to object space
// through its frame M (Eq. 1, 4, 13), which QMap caches per frame. It is in
// a public header only because QMap holds it by value.
#pragma once

#include <qmap/vec.h>

namespace qmap::detail {

// For each set s: d_s = p . G_s + offset_s with the gradient G_s = M^T m_s
// (Eq. 1, 13), and Eq. 10's cosine n_q . m_s / |n_q| from n_q . m_s = n . N_s
// (N_s = M^-1 m_s, objectNormal) and |n_q|^2 = n . (normalMetric n) with
// normalMetric = M^-1 M^-T.
struct FoldedSlabs {
    double gradientX[3] = {}, gradientY[3] = {}, gradientZ[3] = {}, offset[3] = {};
    double objectNormalX[3] = {}, objectNormalY[3] = {}, objectNormalZ[3] = {};
    double gradientLength[3] = {};  // |G_s| (+Inf outside 1e-50..1e50), for the footprint's quick exit
    Mat3 normalMetric{1.0};
};

}  // namespace qmap::detail
