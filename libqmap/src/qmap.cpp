// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14), and its
// compositing block (Fig. 12): its construction and frame here, the data
// path in src/shade_path.cpp.
#include <qmap/qmap.h>

#include "tables.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap {

namespace {
const QMapParams& checked(const QMapParams& p) {
    std::vector<Problem> problems = validate(p);
    if (!problems.empty()) throw InvalidParams(std::move(problems));
    return p;
}
}  // namespace

QMap::QMap(const QMapParams& params, void* sampleContext)
    : params_(checked(params)), tables_(std::make_shared<const detail::Tables>(params_, sampleContext)) {
    in_ = &tables_->in;
    out_ = &tables_->out;
    caseIndependent_ = tables_->caseIndependent;
    cacheFrame();
}

void QMap::transform(const Transform& t) {
    params_.objectFromQMap = params_.objectFromQMap.followedBy(t);
    cacheFrame();
}

void QMap::cacheFrame() {
    qmapFromObject_ = params_.objectFromQMap.inverse;
    normalToQMap_ = glm::transpose(Mat3(params_.objectFromQMap.forward));
    folded_ = tables_->slabs.fold(qmapFromObject_, Mat3(params_.objectFromQMap.forward));
}

Vec3 QMap::squiggle(const Vec3& y, double I) const { return tables_->squiggle(y, I); }

int QMap::fracture(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    return tables_->fracture(z, n, images, normals);
}

bool QMap::usesFootprint() const { return (params_.filter || params_.screenGap > 0.0) && !caseIndependent_; }

std::size_t QMap::tableBytes() const {
    const detail::Tables& t = *tables_;
    return sizeof(detail::Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes() + t.adapt.bytes();
}

}  // namespace qmap
