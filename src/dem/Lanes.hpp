// Number types for evaluating the contact law of ContactKernel.hpp on one
// contact or on two contacts side by side.
//
// Why: evaluating one contact is a long chain of dependent operations (two
// square roots and two divisions among them), and the processor cannot
// overlap much of one contact's chain with the next one's. Two contacts
// carried in the two lanes of one SIMD register share the same instructions
// and the same latency (the dense-bed benchmark's contact loop runs about a
// third faster). The lanes do the IEEE double operations of the scalar code,
// so both evaluations agree to round-off (only the order of the additions in
// a dot product may differ from Eigen's).
//
//   Lanes2   two doubles (GCC/Clang vector extension; on x86-64 one SSE2 register)
//   Mask2    result of comparing Lanes2, one all-ones/all-zeros lane each
//   Vec3x2   a 3-vector of Lanes2: component x holds the x of both contacts
//
// The overloads at the end give double and Vec3 the same vocabulary
// (dot, cross, select, any, sqrt, setZero), so the law is written once for both.
#pragma once

#include "dem/Vec3.hpp"

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem
{
namespace lanes
{

#if defined(__GNUC__)  // GCC, Clang and compatible compilers
using Double2 = double __attribute__((vector_size(16)));
using Int2 = std::int64_t __attribute__((vector_size(16)));
#else
#error "dem/Lanes.hpp needs the GCC/Clang vector extensions"
#endif

struct Mask2
{
    Int2 v;  // -1 (true) or 0 (false) per lane
};

struct Lanes2
{
    Double2 v;

    Lanes2() = default;
    Lanes2(double a) : v(Double2{a, a}) {}  // broadcast
    Lanes2(double a, double b) : v(Double2{a, b}) {}
    explicit Lanes2(Double2 d) : v(d) {}

    double operator[](int lane) const { return v[lane]; }
};

inline Lanes2 operator+(Lanes2 a, Lanes2 b) { return Lanes2(a.v + b.v); }
inline Lanes2 operator-(Lanes2 a, Lanes2 b) { return Lanes2(a.v - b.v); }
inline Lanes2 operator*(Lanes2 a, Lanes2 b) { return Lanes2(a.v*b.v); }
inline Lanes2 operator/(Lanes2 a, Lanes2 b) { return Lanes2(a.v/b.v); }
inline Lanes2 operator-(Lanes2 a) { return Lanes2(-a.v); }
inline Lanes2 operator+(Lanes2 a, double b) { return a + Lanes2(b); }
inline Lanes2 operator+(double a, Lanes2 b) { return Lanes2(a) + b; }
inline Lanes2 operator-(Lanes2 a, double b) { return a - Lanes2(b); }
inline Lanes2 operator-(double a, Lanes2 b) { return Lanes2(a) - b; }
inline Lanes2 operator*(Lanes2 a, double b) { return a*Lanes2(b); }
inline Lanes2 operator*(double a, Lanes2 b) { return Lanes2(a)*b; }
inline Lanes2 operator/(Lanes2 a, double b) { return a/Lanes2(b); }
inline Lanes2 operator/(double a, Lanes2 b) { return Lanes2(a)/b; }

inline Mask2 operator<(Lanes2 a, Lanes2 b) { return {a.v < b.v}; }
inline Mask2 operator>(Lanes2 a, Lanes2 b) { return {a.v > b.v}; }
inline Mask2 operator==(Lanes2 a, Lanes2 b) { return {a.v == b.v}; }
inline Mask2 operator!=(Lanes2 a, Lanes2 b) { return {a.v != b.v}; }
inline Mask2 operator<(Lanes2 a, double b) { return a < Lanes2(b); }
inline Mask2 operator>(Lanes2 a, double b) { return a > Lanes2(b); }
inline Mask2 operator==(Lanes2 a, double b) { return a == Lanes2(b); }
inline Mask2 operator!=(Lanes2 a, double b) { return a != Lanes2(b); }

inline bool any(Mask2 m) { return (m.v[0] | m.v[1]) != 0; }

inline Lanes2 select(Mask2 m, Lanes2 a, Lanes2 b)
{
    // bitwise blend: the lanes of a where m is set, of b elsewhere
    return Lanes2(reinterpret_cast<Double2>((reinterpret_cast<Int2>(a.v) & m.v) |
                                            (reinterpret_cast<Int2>(b.v) & ~m.v)));
}

inline Lanes2 sqrt(Lanes2 a)
{
#if defined(__SSE2__)
    return Lanes2(reinterpret_cast<Double2>(_mm_sqrt_pd(reinterpret_cast<__m128d>(a.v))));
#else
    return Lanes2(std::sqrt(a.v[0]), std::sqrt(a.v[1]));
#endif
}

struct Vec3x2
{
    Lanes2 x, y, z;

    // the vectors of lane 0 and lane 1
    Vec3x2() = default;
    Vec3x2(Lanes2 x_, Lanes2 y_, Lanes2 z_) : x(x_), y(y_), z(z_) {}
    Vec3x2(const Vec3& a, const Vec3& b) : x(a.x(), b.x()), y(a.y(), b.y()), z(a.z(), b.z()) {}

    Vec3 lane(int l) const { return Vec3(x[l], y[l], z[l]); }
};

inline Vec3x2 operator+(const Vec3x2& a, const Vec3x2& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3x2 operator-(const Vec3x2& a, const Vec3x2& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3x2 operator*(Lanes2 s, const Vec3x2& a) { return {s*a.x, s*a.y, s*a.z}; }
inline Vec3x2 operator*(double s, const Vec3x2& a) { return Lanes2(s)*a; }

inline Lanes2 dot(const Vec3x2& a, const Vec3x2& b) { return a.x*b.x + a.y*b.y + a.z*b.z; }
inline Vec3x2 cross(const Vec3x2& a, const Vec3x2& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}
inline void setZero(Vec3x2& a) { a = {0.0, 0.0, 0.0}; }
inline Vec3x2 select(Mask2 m, const Vec3x2& a, const Vec3x2& b)
{
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// The same vocabulary for one contact.
inline bool any(bool b) { return b; }
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Vec3 select(bool m, const Vec3& a, const Vec3& b) { return m ? a : b; }
inline double sqrt(double a) { return std::sqrt(a); }
inline double dot(const Vec3& a, const Vec3& b) { return a.dot(b); }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return a.cross(b); }
inline void setZero(Vec3& a) { a.setZero(); }

}
}
