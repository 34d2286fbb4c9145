// 3-vectors and quaternions of a lane type T (double, or DoublePair for two items at once), for
// kernels written once for both. Every operation repeats, lane by lane, the operations of the
// Eigen expression it stands for in the same order: v.dot(w) is (x x' + y y') + z z' (see dot),
// v.norm() the square root of v.dot(v), q * v is v + w uv + q.vec() x uv with uv = 2 (q.vec() x v)
// (Eigen's Quaternion::_transformVector), so that results are Eigen's to the bit.
#pragma once

#include "engine/core/double_pair.hpp"
#include "engine/core/vec.hpp"

namespace benthic {

template <class T>
struct Vec3Of {
  T x, y, z;
};

template <class T>
Vec3Of<T> operator+(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Vec3Of<T> operator-(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
Vec3Of<T> operator-(const Vec3Of<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
Vec3Of<T> operator*(const T& s, const Vec3Of<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
Vec3Of<T> operator*(const Vec3Of<T>& a, const T& s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
Vec3Of<T> operator/(const Vec3Of<T>& a, const T& s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T, class M>
Vec3Of<T> select(const M& mask, const Vec3Of<T>& if_set, const Vec3Of<T>& if_clear) {
  return {select(mask, if_set.x, if_clear.x), select(mask, if_set.y, if_clear.y),
          select(mask, if_set.z, if_clear.z)};
}
// Eigen sums a vectorised 3-vector reduction as (x + y) + z (a packet of two, then the rest) and
// an unvectorised one as x + (y + z) (halves): follow whichever Eigen does in this build.
template <class T>
T dot(const Vec3Of<T>& a, const Vec3Of<T>& b) {
#if defined(EIGEN_VECTORIZE)
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
#else
  return a.x * b.x + (a.y * b.y + a.z * b.z);
#endif
}
template <class T>
T norm(const Vec3Of<T>& a) {
  return sqrt_of(dot(a, a));
}
template <class T>
Vec3Of<T> cross(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class T>
struct QuatOf {
  T w;
  Vec3Of<T> vec;
};

template <class T>
QuatOf<T> conjugate(const QuatOf<T>& q) {
  return {q.w, -q.vec};
}
// q * v, as Eigen's Quaternion::_transformVector computes it.
template <class T>
Vec3Of<T> rotate(const QuatOf<T>& q, const Vec3Of<T>& v) {
  Vec3Of<T> uv = cross(q.vec, v);
  uv = uv + uv;
  return (v + q.w * uv) + cross(q.vec, uv);
}

// The lane value of Eigen vectors and quaternions chosen by `of(l)` for each lane l.
template <class T, class F>
Vec3Of<T> gather_vec(F&& of) {
  return {Lanes<T>::gather([&](int l) { return of(l).x(); }),
          Lanes<T>::gather([&](int l) { return of(l).y(); }),
          Lanes<T>::gather([&](int l) { return of(l).z(); })};
}
template <class T, class F>
QuatOf<T> gather_quat(F&& of) {
  return {Lanes<T>::gather([&](int l) { return of(l).w(); }),
          gather_vec<T>([&](int l) { return of(l).vec(); })};
}
// Lane l of v as an Eigen vector.
template <class T>
Vec3 lane_vec(const Vec3Of<T>& v, int l) {
  return {lane(v.x, l), lane(v.y, l), lane(v.z, l)};
}

}  // namespace benthic
