// Procedural scenes, each a pure function of (seed, size).
//
// Determinism: the PRNG is SplitMix64 (below) and the geometry uses only
// IEEE-exact operations (+ - * / sqrt) plus our own sine/cosine
// (deterministic_sin/cos), never std::uniform_*_distribution or libm
// transcendentals, whose results differ between standard libraries. Built as
// C++17 (-std=c++17, not gnu++17) GCC does not contract a*b+c into FMA, so the
// same seed gives the same bits on every conforming x86-64 build.
#pragma once

#include "scenes/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace bvh::scenes {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, full-period, good enough here.
class SplitMix64 {
public:
    explicit SplitMix64(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // [0, 1) with 53 random bits.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // [0, n) for n > 0 (multiply-shift; the bias is below 2^-32 for n < 2^32).
    uint32_t below(uint32_t n) { return uint32_t(((next() >> 32) * uint64_t(n)) >> 32); }

private:
    uint64_t state_;
};

// sin/cos from + - * only (Cody-Waite reduction, Taylor series to x^17 on
// [-pi/4, pi/4]; error about 1e-16 for |x| < 1e6).
double deterministic_sin(double x);
double deterministic_cos(double x);

// A cloth grid (2*nx*ny triangles, nx*ny close to target/2) draped over a unit
// sphere: flat on the cap, hanging with angular folds and small wrinkles
// around it. Extent about [-2, 2] x [-2.4, 1.05] x [-2, 2].
Scene make_cloth(uint64_t seed, std::size_t target_triangles = 92000);

// A 24 x 4 x 18 room: tessellated floor, ceiling and walls (~20% of the
// triangles), tables with cylinder legs, chairs, wall shelves full of books,
// and many small objects (cups, boxes, balls, plates) on tables, shelves and
// the floor until the target is met; the exact count is target_triangles
// (minus one if the remainder is odd) for targets above ~25000 (furniture
// alone is ~18600 triangles).
Scene make_room(uint64_t seed, std::size_t target_triangles = 280000);

// A closed, watertight, scan-like surface: a cube-sphere (12*n^2 triangles,
// n = round(sqrt(target/12))) with shared edge vertices, displaced by a sum of
// random sine waves over the sphere and a little per-vertex "scanner noise",
// stretched into an ellipsoid. Any size from 12 triangles to millions.
Scene make_scan(uint64_t seed, std::size_t target_triangles);
// The triangles make_scan(seed, target_triangles) makes: 12 n^2.
std::size_t scan_triangles(std::size_t target_triangles);

// "Teapot in a stadium": a dense displaced sphere of radius ~1 at the origin
// (about teapot_triangles) standing on the field of a stadium bowl of radius
// stadium_radius, made of 80 large triangles (field fan + two stand bands).
Scene make_teapot_in_stadium(uint64_t seed, std::size_t teapot_triangles = 20000, double stadium_radius = 1e5);

// Degenerate and numerically awkward triangle sets (DESIGN.md "Numerical
// robustness"). `count` triangles unless stated.
enum class DegenerateKind {
    Single,        // exactly one triangle; count ignored
    Identical,     // count copies of one triangle: all boxes and centroids identical
    Plane,         // random soup with z == 1.5 exactly: zero extent on z
    Line,          // all vertices on the line y == -2, z == 3: triangles are segments
    HugeCoords,    // soup spread over [-1e30, 1e30]^3, triangles ~1e28..1e29 wide
    TinyCoords,    // soup spread over [-1e-30, 1e-30]^3 (normal floats)
    AreaOverflow,  // centres spread over +-1e20..1e37, sizes 1e14 up to the spread (log-uniform):
                   // most triangle boxes' and the scene box's surface areas overflow float
    FewPrims,      // a handful (count, e.g. 5) of triangles: fewer than the 16 bins
    RandomSoup,    // count random triangles in [-1, 1]^3, sizes up to 0.1
};
Scene make_degenerate(DegenerateKind kind, uint64_t seed, std::size_t count);
std::string to_string(DegenerateKind kind);

}  // namespace bvh::scenes
