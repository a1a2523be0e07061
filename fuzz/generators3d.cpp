// fuzz/generators3d.cpp — see generators3d.hpp. Every word is read in its own statement: the order in which a
// function's arguments are evaluated is unspecified in C++ (GCC and Clang differ), and the decoders must read the
// same words into the same coordinates under every compiler (the fuzz build is Clang, the unit tests GCC).
#include "fuzz/generators3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace fcv::fuzz {

double word_coordinate(std::uint64_t w) {
  double d;
  std::memcpy(&d, &w, sizeof d);
  const double a = std::fabs(d);
  if (a == 0 || (a >= 0x1p-64 && a <= 0x1p64)) return d;  // NaN and infinities fail both tests
  return std::ldexp(static_cast<double>(static_cast<int>(w % 17) - 8), -3);
}

namespace {

using V3 = std::array<double, 3>;

Contact contact(const V3& p, const V3& n) {
  Contact c;
  c.p = p;
  c.n = n;
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) c.n = {0, 0, 1};  // a zero normal is not a contact
  return c;
}

double dyadic(WordSource& s, int den_log2 = 3, int span = 8) {  // k / 2^den_log2, |k| <= span
  return std::ldexp(static_cast<double>(s.range(-span, span)), -den_log2);
}

double pow2(WordSource& s, int lo, int hi) { return std::ldexp(1.0, s.range(lo, hi)); }

double nudge(double x, int ulps) {
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, ulps > 0 ? INFINITY : -INFINITY);
  return x;
}

double pick_mu(WordSource& s) {
  static const double kMu[] = {0.0, kMuTan10, 0.5, 1.0, 0.75, 1e6, kMuTan10};
  const std::uint32_t k = s.below(8);
  if (k < 7) return kMu[k];
  const double u = std::ldexp(static_cast<double>(s.next() >> 12), -51);  // [0, 2)
  return u > 0 ? u : 0x1p-51;
}

ContactSet finish(std::vector<Contact> v, const char* name, double mu) {
  ContactSet cs;
  cs.object = name;
  cs.dim = 3;
  cs.mu = mu;
  cs.contacts = std::move(v);
  return cs;
}

// Integer directions: the axes, face diagonals, and a few of integer length (Pythagorean quadruples).
const int kDirs[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, -1, 0}, {0, 1, 1},
                        {1, 1, 1}, {1, 2, 2}, {0, 3, 4}, {2, 3, 6}, {1, -2, 3}, {4, 4, 7}};
constexpr std::uint32_t kNumDirs = sizeof kDirs / sizeof kDirs[0];

V3 signed_dir(WordSource& s) {
  const int* d = kDirs[s.below(kNumDirs)];
  const double sg = s.below(2) ? -1.0 : 1.0;
  return {sg * d[0], sg * d[1], sg * d[2]};
}

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// An axis-aligned box: centre k/4 (|k| <= 4), half sizes k/4 (1 <= k <= 8).
struct Box {
  V3 c, h;
};
Box read_box(WordSource& s) {
  Box b;
  for (int d = 0; d < 3; ++d) {
    b.c[d] = dyadic(s, 2, 4);
    b.h[d] = std::ldexp(static_cast<double>(s.range(1, 8)), -2);
  }
  return b;
}

// A contact on a face of the box (edges and corners included), its inward axis normal of length 2^k, |k| <= 2.
// Every coordinate is a multiple of 1/32: exact.
Contact on_box(WordSource& s, const Box& b) {
  const int a = static_cast<int>(s.below(3));
  const double sg = s.below(2) ? 1.0 : -1.0;
  V3 p, n{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    if (d == a) {
      p[d] = b.c[d] + sg * b.h[d];
    } else {
      const double t = dyadic(s, 3, 8);
      p[d] = b.c[d] + b.h[d] * t;
    }
  }
  n[a] = -sg * pow2(s, -2, 2);
  return contact(p, n);
}

ContactSet nudged_exact(WordSource& s) {
  const double mu = pick_mu(s);
  const Box b = read_box(s);
  const int count = 4 + s.range(0, 2);
  std::vector<Contact> v;
  for (int i = 0; i < count; ++i) v.push_back(on_box(s, b));
  const int nudges = 1 + s.range(0, 2);
  for (int k = 0; k < nudges; ++k) {
    Contact& c = v[s.below(static_cast<std::uint32_t>(count))];
    const std::uint32_t which = s.below(6);
    double& x = which < 3 ? c.p[which] : c.n[which - 3];
    const int mag = s.range(1, 4);
    x = nudge(x, s.below(2) ? mag : -mag);  // an axis component of a normal stays nonzero; a zero one turns subnormal
  }
  return finish(std::move(v), "nudged-exact", mu);
}

// Spheres with integer radius vectors of one length: Pythagorean quadruples (a² + b² + c² = m²).
struct Sphere {
  int m, bases;
  int d[3][3];
};
const Sphere kSpheres[] = {
    {3, 2, {{1, 2, 2}, {0, 0, 3}, {0, 0, 0}}},
    {5, 2, {{0, 3, 4}, {0, 0, 5}, {0, 0, 0}}},
    {7, 2, {{2, 3, 6}, {0, 0, 7}, {0, 0, 0}}},
    {9, 3, {{1, 4, 8}, {4, 4, 7}, {0, 0, 9}}},
    {11, 3, {{2, 6, 9}, {6, 6, 7}, {0, 0, 11}}},
};
const int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

V3 sphere_dir(WordSource& s, const Sphere& f) {
  const int* b = f.d[s.below(static_cast<std::uint32_t>(f.bases))];
  const int* pm = kPerms[s.below(6)];
  const std::uint32_t signs = s.below(8);
  V3 d;
  for (int k = 0; k < 3; ++k) d[k] = ((signs >> k) & 1u ? -1.0 : 1.0) * b[pm[k]];
  return d;
}

ContactSet concurrent(WordSource& s) {
  const double mu = pick_mu(s);
  const int count = 4 + s.range(0, 2);
  const bool exact = s.below(4) != 0;
  const Sphere& f = kSpheres[s.below(5)];
  std::vector<Contact> v;
  V3 c;
  if (exact) {
    // p = c + r d, n = −2^k d with d an integer vector of length m: every line of action passes through c exactly
    for (int d = 0; d < 3; ++d) c[d] = dyadic(s, 3, 8);
    if (c[0] == 0 && c[1] == 0 && c[2] == 0) c[0] = 0.125;  // off the origin
    const double r = std::ldexp(static_cast<double>(s.range(1, 8)), -3);
    for (int i = 0; i < count; ++i) {
      const V3 d = sphere_dir(s, f);
      const double ns = pow2(s, -2, 2);
      v.push_back(contact({c[0] + r * d[0], c[1] + r * d[1], c[2] + r * d[2]}, {-ns * d[0], -ns * d[1], -ns * d[2]}));
    }
  } else {
    // any centre and radius (raw words), unit directions d/m rounded, p = c + R u rounded, and n = c − p rounded
    // (often exact, by Sterbenz's lemma) or n = −u: the normals point at the centre as nearly as doubles allow
    for (int d = 0; d < 3; ++d) c[d] = word_coordinate(s.next());
    double R = std::fabs(word_coordinate(s.next()));
    if (R == 0) R = 0.5;
    const bool difference = s.below(2) != 0;
    for (int i = 0; i < count; ++i) {
      const V3 d = sphere_dir(s, f);
      const V3 u{d[0] / f.m, d[1] / f.m, d[2] / f.m};
      const V3 p{c[0] + R * u[0], c[1] + R * u[1], c[2] + R * u[2]};
      V3 n = difference ? V3{c[0] - p[0], c[1] - p[1], c[2] - p[2]} : V3{-u[0], -u[1], -u[2]};
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) n = {-d[0], -d[1], -d[2]};
      v.push_back(contact(p, n));
    }
  }
  return finish(std::move(v), "concurrent", mu);
}

// Two planes u·x = u·c ± h|u|², contacts p = c ± h u + t₁ v₁ + t₂ v₂ (v₁, v₂ integer, orthogonal to u), normals
// exactly ∓2^k u. Small dyadic multiples of small integers: exact.
ContactSet parallel_faces(WordSource& s) {
  const double mu = pick_mu(s);
  const V3 u = signed_dir(s);
  int a = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(u[k]) < std::fabs(u[a])) a = k;
  V3 e{0, 0, 0};
  e[a] = 1;
  const V3 v1 = cross(u, e), v2 = cross(u, v1);
  const double h = std::ldexp(static_cast<double>(s.range(1, 4)), -2);
  V3 c;
  for (int d = 0; d < 3; ++d) c[d] = dyadic(s, 2, 4);
  const double scale = pow2(s, -1, 1);
  const int count = 4 + s.range(0, 2);
  std::vector<Contact> v;
  for (int i = 0; i < count; ++i) {
    const double sg = i == 0 ? 1.0 : i == 1 ? -1.0 : (s.below(2) ? 1.0 : -1.0);  // both planes used
    const double t1 = dyadic(s, 3, 4);
    const double t2 = dyadic(s, 3, 4);
    V3 p, n;
    for (int d = 0; d < 3; ++d) {
      p[d] = c[d] + sg * h * u[d] + t1 * v1[d] + t2 * v2[d];
      n[d] = -sg * scale * u[d];
    }
    v.push_back(contact(p, n));
  }
  return finish(std::move(v), "parallel-faces", mu);
}

// 2–4 base contacts from raw words (word_coordinate), then copies of earlier contacts: exact repeats, or mirrors
// through a coordinate plane x_a = 0 (p_a and n_a negated). 4–6 contacts in all, at least one copy.
ContactSet mirrored_repeated(WordSource& s) {
  const double mu = pick_mu(s);
  const int base = 2 + s.range(0, 2);
  const int copies = s.range(std::max(1, 4 - base), 6 - base);
  std::vector<Contact> v;
  for (int i = 0; i < base; ++i) {
    V3 p, n;
    for (int d = 0; d < 3; ++d) p[d] = word_coordinate(s.next());
    for (int d = 0; d < 3; ++d) n[d] = word_coordinate(s.next());
    v.push_back(contact(p, n));
  }
  for (int i = 0; i < copies; ++i) {
    const std::uint32_t kind = s.below(4);
    Contact c = v[s.below(static_cast<std::uint32_t>(v.size()))];
    if (kind > 0) {
      c.p[kind - 1] = -c.p[kind - 1];
      c.n[kind - 1] = -c.n[kind - 1];
    }
    v.push_back(c);
  }
  return finish(std::move(v), "mirrored-repeated", mu);
}

// 2–3 antipodal pairs: n_j = −n_i exactly, p_j on the line p_i + t n_i (cones overlapping; t = 0: one point),
// or p_j − p_i = len n_i + μ len t̂ with t̂ a unit axis orthogonal to n_i (the segment on both cones' surfaces:
// the cones exactly touch). Two pairs may get a fifth, unrelated contact.
ContactSet opposite_normals(WordSource& s) {
  const double mu = pick_mu(s);
  const int pairs = 2 + s.range(0, 1);
  std::vector<Contact> v;
  for (int i = 0; i < pairs; ++i) {
    const std::uint32_t mode = s.below(4);  // 0 one point, 1 touching, 2–3 on the common line
    V3 p, d{0, 0, 0}, q;
    if (mode == 1) {
      const int a = static_cast<int>(s.below(3));
      const double sa = s.below(2) ? -1.0 : 1.0;
      const int b = (a + 1 + static_cast<int>(s.below(2))) % 3;
      const double sb = s.below(2) ? -1.0 : 1.0;
      for (int k = 0; k < 3; ++k) p[k] = k == b ? 0.0 : dyadic(s);
      const double len = pow2(s, -2, 1);
      d[a] = sa;
      q = p;
      q[a] = p[a] + sa * len;
      q[b] = sb * (mu * len);  // exact: len is a power of two, p_b = 0
    } else {
      d = signed_dir(s);
      for (int k = 0; k < 3; ++k) p[k] = dyadic(s);
      const double len = mode == 0 ? 0.0 : std::ldexp(static_cast<double>(s.range(1, 8)), -2);
      for (int k = 0; k < 3; ++k) q[k] = p[k] + len * d[k];
    }
    v.push_back(contact(p, d));
    v.push_back(contact(q, {-d[0], -d[1], -d[2]}));
  }
  if (pairs == 2 && s.below(2)) {
    V3 p, n;
    for (int k = 0; k < 3; ++k) p[k] = dyadic(s);
    for (int k = 0; k < 3; ++k) n[k] = dyadic(s, 1, 2);
    v.push_back(contact(p, n));
  }
  return finish(std::move(v), "opposite-normals", mu);
}

// Box or random dyadic contacts scaled by powers of two: mode 0 one exponent for every point and one per normal (a
// similarity and positive normal scalings: the verdict is the unscaled one), mode 1 an exponent per point near a
// common one and one per normal coordinate, mode 2 one per coordinate. Exponents in [−600, 600]; every number stays
// a normal double.
ContactSet exponents(WordSource& s) {
  const double mu = pick_mu(s);
  const Box b = read_box(s);
  const int count = 4 + s.range(0, 2);
  const std::uint32_t mode = s.below(3);
  const int e0 = s.range(-600, 600);
  std::vector<Contact> v;
  for (int i = 0; i < count; ++i) {
    Contact c;
    if (s.below(2)) {
      c = on_box(s, b);
    } else {
      V3 p, n;
      for (int k = 0; k < 3; ++k) p[k] = dyadic(s);
      for (int k = 0; k < 3; ++k) n[k] = dyadic(s, 1, 2);
      c = contact(p, n);
    }
    if (mode == 0) {
      const int f = s.range(-600, 600);
      for (int k = 0; k < 3; ++k) c.p[k] = std::ldexp(c.p[k], e0), c.n[k] = std::ldexp(c.n[k], f);
    } else if (mode == 1) {
      const int e = std::clamp(e0 + s.range(-40, 40), -600, 600);
      for (int k = 0; k < 3; ++k) c.p[k] = std::ldexp(c.p[k], e);
      for (int k = 0; k < 3; ++k) c.n[k] = std::ldexp(c.n[k], s.range(-600, 600));
    } else {
      for (int k = 0; k < 3; ++k) c.p[k] = std::ldexp(c.p[k], s.range(-600, 600));
      for (int k = 0; k < 3; ++k) c.n[k] = std::ldexp(c.n[k], s.range(-600, 600));
    }
    v.push_back(c);
  }
  return finish(std::move(v), "exponents", mu);
}

// Box contacts turned by a rotation with rational entries, from an integer quaternion (w, x, y, z), N = w²+x²+y²+z²:
// w = 1 is the Cayley transform of the skew matrix of (x, y, z); general w gives rotations whose columns are
// Pythagorean quadruples over N. Entries rounded to double (one division each), then p' = R p + t, n' = R n in
// double.
ContactSet rational_rotation(WordSource& s) {
  const double mu = pick_mu(s);
  const Box b = read_box(s);
  const int count = 4 + s.range(0, 2);
  std::vector<Contact> v;
  for (int i = 0; i < count; ++i) v.push_back(on_box(s, b));
  const bool cayley = s.below(2) != 0;
  const long w = cayley ? 1 : s.range(0, 3);
  long x = s.range(-3, 3);
  const long y = s.range(-3, 3);
  const long z = s.range(-3, 3);
  if (x == 0 && y == 0 && z == 0) x = 1;  // not the identity
  const double N = static_cast<double>(w * w + x * x + y * y + z * z);
  const long num[3][3] = {{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  double R[3][3];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) R[r][k] = static_cast<double>(num[r][k]) / N;
  V3 t{0, 0, 0};
  if (s.below(2))
    for (int k = 0; k < 3; ++k) t[k] = dyadic(s);
  for (auto& c : v) {
    V3 p, n;
    for (int r = 0; r < 3; ++r) {
      p[r] = R[r][0] * c.p[0] + R[r][1] * c.p[1] + R[r][2] * c.p[2] + t[r];
      n[r] = R[r][0] * c.n[0] + R[r][1] * c.n[1] + R[r][2] * c.n[2];
    }
    c = contact(p, n);
  }
  return finish(std::move(v), "rational-rotation", mu);
}

}  // namespace

const std::vector<GeneratorClass>& spatial_generator_classes() {
  static const std::vector<GeneratorClass> g = {
      {"nudged-exact", "contacts on the faces of a dyadic box, axis normals, a few coordinates nudged by ulps",
       nudged_exact},
      {"concurrent", "contacts on a sphere off the origin, normals at its centre (lines of action concurrent)",
       concurrent},
      {"parallel-faces", "contacts on two parallel planes with exactly opposite normals", parallel_faces},
      {"mirrored-repeated", "raw contacts, then exact repeats and mirrors through coordinate planes",
       mirrored_repeated},
      {"opposite-normals", "antipodal pairs with exactly opposite normals, cones overlapping or exactly touching",
       opposite_normals},
      {"exponents", "box and dyadic contacts scaled by 2^e, e in [-600, 600]", exponents},
      {"rational-rotation", "box contacts turned by a rational rotation (integer quaternion), rounded",
       rational_rotation},
  };
  return g;
}

ContactSet decode_any_spatial(WordSource& src, std::string* class_name) {
  const auto& g = spatial_generator_classes();
  const auto& cls = g[src.below(static_cast<std::uint32_t>(g.size()))];
  if (class_name) *class_name = cls.name;
  return cls.make(src);
}

}  // namespace fcv::fuzz
