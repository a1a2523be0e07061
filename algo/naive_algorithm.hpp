// algo/naive_algorithm.hpp — thesis ch. IV §4.4.1, "Direct Approach for Frictionless Contact Cases".
// Contract: decides FC (four planar frictionless contacts).
//
// The algorithm, as the section gives it (Proposition 2.9): the quadruple is FC iff −w4 lies in the interior of the
// cone of w1, w2, w3. The cone is the intersection of three half spaces; the plane bounding H_ab contains w_a and
// w_b, its normal is w_a × w_b or w_b × w_a, "the side of w3 with respect to the plane determines the normal
// vector" (the normal is flipped when the third wrench is on its negative side). Then −w4 is tested against the
// three half spaces.
//
// Our reading, stated because the text is loose in two places:
//  * The section says "we test whether −w4 lies outside all half spaces"; Proposition 2.9 needs −w4 *inside* all
//    three (strictly, for the interior), so the test is dot(n_ab, −w4) > 0 for all three normals.
//  * When the third wrench lies exactly on the plane (dot == 0, a flat cone) the section says nothing; the faithful
//    code keeps w_a × w_b unflipped, as a literal implementation does. The exact tier shows this is an algorithmic
//    gap (three coplanar wrenches, e.g. three contacts on one side of a rectangle): `naive-corrected` answers
//    "not FC" for a flat cone, and is otherwise the same code.
//
// This header has no include guard on purpose: each float variant's translation unit includes it inside its own
// unnamed namespace, so every variant keeps its own instantiation under its own floating-point flags
// (-ffp-contract=off for `naive`, FMA contraction for `naive-fma`) and the linker can never merge them.
// It is a template on the scalar, so the same code runs in double, long double and exactly (CGAL::Mpzf, mpq_class).

template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T>
inline Vec3<T> planar_wrench(const fcv::Contact& c) {
  const T px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
  T t = px * ny - py * nx;
  return Vec3<T>{nx, ny, t};
}

template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  T x = a.y * b.z - a.z * b.y;
  T y = a.z * b.x - a.x * b.z;
  T z = a.x * b.y - a.y * b.x;
  return Vec3<T>{x, y, z};
}

template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  T s = a.x * b.x + a.y * b.y + a.z * b.z;
  return s;
}

template <class T>
inline Vec3<T> neg(const Vec3<T>& a) {
  return Vec3<T>{T(-a.x), T(-a.y), T(-a.z)};
}

// Normal of the plane through a and b, oriented so that `other` is on its positive side.
// Returns false when `other` lies on the plane (flat cone); the normal is then w_a × w_b unflipped.
template <class T>
inline bool half_space(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& other, Vec3<T>& normal) {
  normal = cross(a, b);
  T side = dot(normal, other);
  if (side < 0) normal = neg(normal);
  return !(side == 0);
}

template <class T, bool Corrected>
inline bool naive_fc(const Vec3<T>& w1, const Vec3<T>& w2, const Vec3<T>& w3, const Vec3<T>& w4) {
  Vec3<T> h12, h13, h23;
  const bool f12 = half_space(w1, w2, w3, h12);
  const bool f13 = half_space(w1, w3, w2, h13);
  const bool f23 = half_space(w2, w3, w1, h23);
  if (Corrected && !(f12 && f13 && f23)) return false;  // flat cone: no interior
  const Vec3<T> m = neg(w4);
  return dot(h12, m) > 0 && dot(h13, m) > 0 && dot(h23, m) > 0;
}
