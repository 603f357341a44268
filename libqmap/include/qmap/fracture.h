// N, the multi-valued "fracture" transform (Eq. 7).
#pragma once

#include <qmap/params.h>
#include <qmap/vec.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace qmap {

// A cube of edge D_N, repeated periodically, is cut into N_N^3 boxes of edge
// h = D_N / N_N. Box (i, j, k) (global cell indices; its table entry is the
// indices modulo N_N) has centre c = ((i, j, k) + 1/2) h and a seeded random
// rotation m = Rz Ry Rx about c (x first), each angle uniform in
// [-theta, theta]. z lies in the rotated box when l = m^-1 (z - c) has every
// component in [-h/2, h/2); its image is then c + l and its normal m^-1 n.
//
// Only boxes whose centre is within 0.87 h (>= the circumradius sqrt(3)/2 h)
// can hold z, and they lie among 8 of the 27 cells around z's cell (per axis,
// z's own cell and the nearer neighbour; the farther one is more than h
// away), so at most 8 images result. Which of those 8 boxes can reach z is
// tabulated at construction: each cell is cut into S^3 subcells, and one
// byte per subcell marks the candidates whose rotated box meets it (by a
// conservative test, so no box that holds a point of the subcell is left
// out). A lookup runs the exact test l = m^-1 (z - c) on those alone: 1.5
// boxes on average with S = 8 at theta = 15 degrees (1.2 with S = 16), where
// 2.8 lie within 0.87 h. S is the largest of 16, 8, 4 that keeps the bytes
// within 64 KB (N_N <= 2: 16, <= 5: 8, <= 10: 4). Without a table (N_N > 10)
// and for |z| / h >= 2^24, the lookup takes the 8 cells and skips those
// beyond 0.87 h by squared distance. Both ways give the same images, bit
// for bit, in the same order.
//
// The tables (one m^-1 per box, the candidate bytes) depend only on theta,
// N_N and the seed, not on D_N: Fractures with equal (angle, samples, seed)
// share one immutable table, built once while any of them is alive (a
// process-wide map under a lock, at construction only; lookups take no lock).
class Fracture {
public:
    static constexpr int kMaxImages = 27;
    static constexpr std::uint64_t kStream = 0xF;
    static constexpr double kReach = 0.87;  // candidate radius, in units of h

    Fracture() = default;  // the identity
    explicit Fracture(const FractureParams& p);

    // True when theta = 0 (or no fracture was given): one image, z itself.
    bool identity() const { return identity_; }

    // Writes the images of z (and, when normals is not null, of n) and returns
    // how many (0..kMaxImages). Both arrays must have room for kMaxImages
    // (slots past the count may be overwritten as scratch).
    int operator()(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
        if (identity_) {  // inline: a Q-map without fracture pays no call
            images[0] = z;
            if (normals) normals[0] = n;
            return 1;
        }
        return lookup(z, n, images, normals);
    }

    int samples() const { return n_; }
    double boxEdge() const { return h_; }  // h
    // m^-1 of table box (i, j, k), 0 <= i, j, k < N_N.
    const Mat3& rotationInverse(int i, int j, int k) const {
        return inverse_[(static_cast<std::size_t>(i) * n_ + j) * n_ + k];
    }
    // Centre of the box with global cell indices (i, j, k): (index + 1/2) h.
    Vec3 boxCentre(double i, double j, double k) const {
        return Vec3((i + 0.5) * h_, (j + 0.5) * h_, (k + 0.5) * h_);
    }
    // Subcells per cell edge of the candidate table (S), 0 when there is none.
    int subcells() const { return sub_; }
    // The shared table's identity: equal for Fractures that share one.
    const void* tableId() const { return table_.get(); }
    // How many distinct tables the Fractures alive in this process hold.
    static std::size_t sharedTables();
    // Bytes of the table this Fracture reads (counted in full by every
    // Fracture that shares it, as by every copy of one QMap).
    std::size_t bytes() const;
    std::string toString() const;

    struct Table;  // m^-1 per box and the candidate bytes (fracture.cpp)

    // operator() on Stack::shade's path for the instruction set Isa, a tag
    // type of libqmap's own sources (src/shade_path.cpp defines and
    // instantiates it; not for callers; qmap/isa.h).
    template <class Isa>
    int imagesOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;

private:
    int lookup(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;        // theta != 0
    int sphereSearch(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;  // the 0.87 h path
    template <class Isa>
    int lookupOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;
    template <class Isa>
    int sphereSearchOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;
    bool identity_ = true;
    int n_ = 1;
    int sub_ = 0;  // S, a power of two, or 0
    std::uint32_t modBias_ = 0;  // a multiple of N_N >= 2^24, so cell + bias >= 0
    std::uint64_t modMul_ = 0;   // ceil(2^32 / N_N): (x * modMul_) >> 32 = x / N_N for x < 2^26
    double h_ = 1.0, invH_ = 1.0, invN_ = 1.0, reach2_ = 0.0, halfH_ = 0.5;
    double thetaDegrees_ = 0.0;
    std::shared_ptr<const Table> table_;
    const Mat3* inverse_ = nullptr;               // table_'s m^-1, index (i * N + j) * N + k
    const std::uint8_t* candidates_ = nullptr;    // table_'s bytes, index cell * S^3 + subcell
};

}  // namespace qmap
