// fuzz/generators.cpp — see generators.hpp. Every class builds an *exact* degenerate configuration from small
// integers and dyadic rationals (so the degeneracy is exact in the doubles), then some classes perturb it by a few
// ulps or by rounding a rational rotation, which is where float methods break.
#include "fuzz/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "harness/embedded_corpus.hpp"

namespace fcv::fuzz {

std::uint64_t ByteWords::next() {
  std::uint64_t w = 0;
  for (int i = 0; i < 8; ++i) {
    w <<= 8;
    if (pos_ < n_) w |= d_[pos_++];
  }
  return w;
}

namespace {

Contact contact(double px, double py, double nx, double ny) {
  Contact c;
  c.p = {px, py, 0};
  c.n = {nx, ny, 0};
  if (c.n[0] == 0 && c.n[1] == 0) c.n[0] = 1;  // a zero normal is not a contact
  return c;
}

double dyadic(WordSource& s, int den_log2 = 3, int span = 8) {  // k / 2^den_log2, |k| <= span
  return std::ldexp(static_cast<double>(s.range(-span, span)), -den_log2);
}

double nudge(double x, int ulps) {
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, ulps > 0 ? INFINITY : -INFINITY);
  return x;
}

// integer directions, some of them Pythagorean (rational unit vectors after scaling)
const int kDirs[][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {3, 4}, {-4, 3}, {-3, -4}, {4, -3},
                        {5, 12}, {-12, 5}, {8, -15}, {1, 1}, {-1, 1}, {2, -1}, {7, 24}, {-24, -7}};

ContactSet finish(std::vector<Contact> v, const char* name) {
  ContactSet cs;
  cs.object = name;
  cs.contacts = std::move(v);
  return cs;
}

ContactSet nudged_exact(WordSource& s) {
  static const double bases[][4][4] = {
      {{0.5, -1, 0, 1}, {0.6, 1, 0, -1}, {-1, -0.5, 1, 0}, {1, 0.1, -1, 0}},             // a pinwheel FC grasp
      {{0, -1, 1, 0}, {1, 0, 0, 1}, {-1, 0, -1, -1}, {2, 0, -1, -1}},                    // −w4 on a facet
      {{-0.5, -1, 0, 1}, {0.25, -1, 0, 1}, {0.75, -1, 0, 1}, {1, 0.5, -1, 0}},           // three on a side
      {{1.5, 0.25, -1, 0}, {0.5, 1.25, 0, -1}, {-0.5, 0.25, 1, 0}, {0.5, -0.75, 0, 1}},  // concurrent lines
      {{0, -1, 0, 1}, {0, 1, 0, -1}, {-1, 0, 1, 0}, {1, 0, -1, 0}},                      // antipodal pairs
  };
  const auto& b = bases[s.below(5)];
  std::vector<Contact> v;
  for (const auto& r : b) v.push_back(contact(r[0], r[1], r[2], r[3]));
  const int nudges = 1 + s.range(0, 2);
  for (int k = 0; k < nudges; ++k) {
    Contact& c = v[s.below(4)];
    double* coord = s.below(2) ? &c.p[s.below(2)] : &c.n[s.below(2)];
    *coord = nudge(*coord, s.range(-4, 4));
  }
  if (s.below(2)) v.push_back(contact(dyadic(s), dyadic(s), dyadic(s, 1, 2), dyadic(s, 1, 2)));
  return finish(v, "nudged-exact");
}

ContactSet concurrent(WordSource& s) {  // every line of action through c, exactly
  const double cx = dyadic(s), cy = dyadic(s);
  std::vector<Contact> v;
  const int n = 4 + s.range(0, 2);
  for (int i = 0; i < n; ++i) {
    const auto& d = kDirs[s.below(16)];
    const double r = std::ldexp(static_cast<double>(s.range(1, 8)), -2);
    v.push_back(contact(cx + r * d[0], cy + r * d[1], -d[0], -d[1]));  // p = c + r d, n = −d: exact
  }
  if (s.below(3) == 0) v.push_back(contact(dyadic(s), dyadic(s), dyadic(s, 0, 2), dyadic(s, 0, 2)));
  return finish(v, "concurrent");
}

ContactSet parallel_sides(WordSource& s) {  // a rectangle with integer side directions u, v = u⊥
  const auto& d = kDirs[s.below(16)];
  const double ux = d[0], uy = d[1], vx = -uy, vy = ux;
  const double h = std::ldexp(static_cast<double>(s.range(1, 4)), -1);
  std::vector<Contact> v;
  const int n = 4 + s.range(0, 3);
  for (int i = 0; i < n; ++i) {
    const double t = dyadic(s, 2, 4), side = s.below(4);
    if (side < 2) {
      const double sg = side == 0 ? 1 : -1;  // on the sides ±h v, normal ∓v
      v.push_back(contact(sg * h * vx + t * ux, sg * h * vy + t * uy, -sg * vx, -sg * vy));
    } else {
      const double sg = side == 2 ? 1 : -1;  // on the sides ±h u
      v.push_back(contact(sg * h * ux + t * vx, sg * h * uy + t * vy, -sg * ux, -sg * uy));
    }
  }
  return finish(v, "parallel-sides");
}

ContactSet mirrored_repeated(WordSource& s) {
  std::vector<Contact> v;
  const int n = 2 + s.range(0, 1);
  for (int i = 0; i < n; ++i) {
    const Contact c = contact(dyadic(s), dyadic(s), dyadic(s, 1, 3), dyadic(s, 1, 3));
    v.push_back(c);
    v.push_back(contact(-c.p[0], c.p[1], -c.n[0], c.n[1]));  // mirrored in the y axis
  }
  v.push_back(v[s.below(static_cast<std::uint32_t>(v.size()))]);  // repeated
  return finish(v, "mirrored-repeated");
}

ContactSet opposite_normals(WordSource& s) {
  std::vector<Contact> v;
  const int pairs = 2 + s.range(0, 1);
  for (int i = 0; i < pairs; ++i) {
    const auto& d = kDirs[s.below(16)];
    const double px = dyadic(s), py = dyadic(s), len = std::ldexp(static_cast<double>(s.range(1, 8)), -2);
    v.push_back(contact(px, py, d[0], d[1]));
    v.push_back(contact(px + len * d[0], py + len * d[1], -d[0], -d[1]));  // antipodal on one line, n exactly −n
  }
  return finish(v, "opposite-normals");
}

ContactSet exponents(WordSource& s) {  // tiny and huge exponents, per contact and per coordinate
  std::vector<Contact> v;
  const int n = 4 + s.range(0, 2);
  const int e0 = s.range(-80, 80);
  for (int i = 0; i < n; ++i) {
    const int e = e0 + s.range(-30, 30);
    Contact c = contact(std::ldexp(dyadic(s, 0, 9) + 0.5, e), std::ldexp(dyadic(s, 0, 9) - 0.25, e + s.range(-3, 3)),
                        std::ldexp(dyadic(s, 0, 4), s.range(-40, 40)), std::ldexp(dyadic(s, 0, 4), s.range(-40, 40)));
    v.push_back(c);
  }
  return finish(v, "exponents");
}

ContactSet rational_rotation(WordSource& s) {  // a square rotated by an angle with rational cos, sin (rounded)
  static const int triples[][3] = {{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}, {20, 21, 29}, {9, 40, 41}};
  const auto& t = triples[s.below(6)];
  const double c = static_cast<double>(t[0]) / t[2], sn = static_cast<double>(t[1]) / t[2];
  std::vector<Contact> v;
  const int n = 4 + s.range(0, 3);
  for (int i = 0; i < n; ++i) {
    const double u = dyadic(s, 3, 8);
    double px, py, nx, ny;
    switch (s.below(4)) {
      case 0: px = u, py = -1, nx = 0, ny = 1; break;
      case 1: px = u, py = 1, nx = 0, ny = -1; break;
      case 2: px = -1, py = u, nx = 1, ny = 0; break;
      default: px = 1, py = u, nx = -1, ny = 0; break;
    }
    v.push_back(contact(c * px - sn * py, sn * px + c * py, c * nx - sn * ny, sn * nx + c * ny));
  }
  return finish(v, "rational-rotation");
}

// ---- whole contact sets (5–40 contacts): what the batch paths (sign table, findints-exact's pencils) run on ----

// A power of two 2^e, e in [lo, hi], as a double (subnormal when e < −1022).
double pow2(WordSource& s, int lo, int hi) { return std::ldexp(1.0, s.range(lo, hi)); }

// x scaled by 2^e, but never to 0 or ∞ (the contact must stay valid): the exponent is clamped so x·2^e is finite and
// non-zero; digits that fall below 2^-1074 are rounded off, which only changes the configuration.
double scaled(double x, int e) {
  if (x == 0) return 0;
  const int ex = std::ilogb(x);
  e = std::max(std::min(e, 1023 - ex), -1074 - ex);
  return std::ldexp(x, e);
}

// The contacts of a whole set, built from exact pieces: polygon sides (contacts sharing a bit-identical normal, on
// one line), pencils of exactly concurrent lines about dyadic centres, parallel lines, repeated contacts, and
// random dyadic contacts. `exp_mode` then rescales: 0 none, 1 all positions by one 2^e (e in [−1000, 960]),
// 2 each normal by its own 2^e (e in [−1074, 1023]), 3 single components tiny or huge (mixed exponents within a
// normal, subnormals among them), 4 all of 1–3.
int g_whole_max = 40;

ContactSet whole_set(WordSource& s, int exp_mode, const char* name) {
  const int n = 5 + s.range(0, g_whole_max - 5);
  std::vector<Contact> v;
  while (static_cast<int>(v.size()) < n) {
    switch (s.below(5)) {
      case 0: {  // a polygon side: one normal, points on its line
        const auto& d = kDirs[s.below(16)];
        const double off = dyadic(s, 2, 8);
        const int k = 2 + s.range(0, 3);
        for (int i = 0; i < k; ++i) {
          const double t = dyadic(s, 3, 16);
          v.push_back(contact(off * d[0] - t * d[1], off * d[1] + t * d[0], -d[0], -d[1]));
        }
        break;
      }
      case 1: {  // a pencil: every line through (cx, cy)
        const double cx = dyadic(s), cy = dyadic(s);
        const int k = 2 + s.range(0, 3);
        for (int i = 0; i < k; ++i) {
          const auto& d = kDirs[s.below(16)];
          const double r = std::ldexp(static_cast<double>(s.range(1, 8)), -2);
          v.push_back(contact(cx + r * d[0], cy + r * d[1], -d[0], -d[1]));
        }
        break;
      }
      case 2: {  // parallel lines: one direction, antipodal or shifted
        const auto& d = kDirs[s.below(16)];
        const double sg = s.below(2) ? 1.0 : -1.0;
        v.push_back(contact(dyadic(s), dyadic(s), sg * d[0], sg * d[1]));
        break;
      }
      case 3:  // a repeated contact, bit for bit
        if (!v.empty()) {
          v.push_back(v[s.below(static_cast<std::uint32_t>(v.size()))]);
          break;
        }
        [[fallthrough]];
      default:
        v.push_back(contact(dyadic(s, 3, 24), dyadic(s, 3, 24), dyadic(s, 2, 6), dyadic(s, 2, 6)));
    }
  }
  v.resize(static_cast<std::size_t>(n));
  const bool pos = exp_mode == 1 || (exp_mode == 4 && s.below(2));
  const bool nor = exp_mode == 2 || (exp_mode == 4 && s.below(2));
  const bool mix = exp_mode == 3 || exp_mode == 4;
  if (pos) {
    const int e = s.range(-1000, 960);
    for (auto& c : v) c.p = {scaled(c.p[0], e), scaled(c.p[1], e), 0};
  }
  if (nor)
    for (auto& c : v)
      if (s.below(3)) {
        const int e = s.range(-1074, 1023);
        c.n = {scaled(c.n[0], e), scaled(c.n[1], e), 0};
      }
  if (mix) {
    const int k = 1 + s.range(0, 3);
    for (int i = 0; i < k; ++i) {
      Contact& c = v[s.below(static_cast<std::uint32_t>(v.size()))];
      const double sg = s.below(2) ? 1.0 : -1.0;
      const double x = s.below(2) ? sg * pow2(s, -1074, -1000) * (1 + s.range(0, 3)) : sg * pow2(s, 900, 1020);
      if (s.below(3)) {  // a normal component, changed in every contact that shares the normal bit for bit (so
                         // sides keep equal force parts: the equal-force rule meets products that underflow)
        const auto old = c.n;
        const std::uint32_t d = s.below(2);
        for (auto& o : v)
          if (o.n == old) o.n[d] = x;
      } else {
        c.p[s.below(2)] = x;
      }
    }
  }
  for (auto& c : v)
    if (c.n[0] == 0 && c.n[1] == 0) c.n[0] = 1;
  return finish(v, name);
}

ContactSet whole_exact(WordSource& s) { return whole_set(s, 0, "whole-exact"); }
ContactSet whole_positions(WordSource& s) { return whole_set(s, 1, "whole-scaled-positions"); }
ContactSet whole_normals(WordSource& s) { return whole_set(s, 2, "whole-scaled-normals"); }
ContactSet whole_mixed(WordSource& s) { return whole_set(s, 3, "whole-mixed-exponents"); }
ContactSet whole_all(WordSource& s) { return whole_set(s, 4, "whole-all"); }

// Start from an exact-geometry corpus object (corpus/2d-exact: points exactly on the boundary, exact normals, so
// its degeneracies are true ones) and nudge one coordinate of one contact by K ulps (K = 0: the object as stored).
// 4–7 contacts: half the time a run of consecutive ones (sorted by boundary parameter: often one side), else any.
template <int K>
ContactSet exact_geometry(WordSource& s) {
  static const std::vector<ContactSet> objs = [] {
    std::vector<ContactSet> v;
    for (auto& x : embedded_exact_objects()) v.push_back(std::move(x.exact));
    return v;
  }();
  const ContactSet& o = objs[s.below(static_cast<std::uint32_t>(objs.size()))];
  const auto n = static_cast<std::uint32_t>(o.size());
  const int k = 4 + s.range(0, 3);
  std::vector<std::uint32_t> idx;
  if (s.below(2)) {
    const std::uint32_t first = s.below(n);
    for (int i = 0; i < k; ++i) idx.push_back((first + static_cast<std::uint32_t>(i)) % n);
  } else {
    while (idx.size() < static_cast<std::size_t>(k)) {  // a taken index moves to the next free one: words that
      std::uint32_t i = s.below(n);                       // run out (libFuzzer: zeros) still end the loop
      while (std::find(idx.begin(), idx.end(), i) != idx.end()) i = (i + 1) % n;
      idx.push_back(i);
    }
  }
  std::sort(idx.begin(), idx.end());
  std::vector<Contact> v;
  for (auto i : idx) v.push_back(o.contacts[i]);
  if (K > 0) {
    Contact& c = v[s.below(static_cast<std::uint32_t>(v.size()))];
    const std::uint32_t which = s.below(4);
    double* coord = which < 2 ? &c.p[which] : &c.n[which - 2];
    *coord = nudge(*coord, s.below(2) ? K : -K);
    if (c.n[0] == 0 && c.n[1] == 0) c.n[0] = 1;
  }
  ContactSet cs = finish(v, "exact-geometry");
  cs.object = o.object;
  return cs;
}


}  // namespace

void set_whole_set_max_contacts(int n) { g_whole_max = std::max(5, std::min(40, n)); }
int whole_set_max_contacts() { return g_whole_max; }

const std::vector<GeneratorClass>& whole_set_classes() {
  static const std::vector<GeneratorClass> g = {
      {"whole-exact", "5-40 contacts: polygon sides, concurrent pencils, parallel lines, repeats, exact", whole_exact},
      {"whole-scaled-positions", "the same, every position scaled by one 2^e, e in [-1000, 960]", whole_positions},
      {"whole-scaled-normals", "the same, normals scaled by their own 2^e, e in [-1074, 1023]", whole_normals},
      {"whole-mixed-exponents", "the same, single coordinates subnormal or near 2^1020", whole_mixed},
      {"whole-all", "the same, all three rescalings at random", whole_all},
  };
  return g;
}

ContactSet decode_whole(WordSource& src, std::string* class_name) {
  const auto& g = whole_set_classes();
  const auto& cls = g[src.below(static_cast<std::uint32_t>(g.size()))];
  if (class_name) *class_name = cls.name;
  return cls.make(src);
}

const std::vector<GeneratorClass>& generator_classes() {
  static const std::vector<GeneratorClass> g = {
      {"nudged-exact", "exact configurations nudged by a few ulps (nextafter)", nudged_exact},
      {"concurrent", "lines of action exactly concurrent", concurrent},
      {"parallel-sides", "contacts on parallel sides of a rectangle with integer side directions", parallel_sides},
      {"mirrored-repeated", "contacts mirrored in an axis, one repeated", mirrored_repeated},
      {"opposite-normals", "antipodal pairs with exactly opposite normals", opposite_normals},
      {"exponents", "coordinates with tiny and huge exponents", exponents},
      {"rational-rotation", "a square rotated by a rational angle, rounded", rational_rotation},
      {"exact-geometry", "4-7 contacts of a corpus/2d-exact object, as stored (true degeneracy)", exact_geometry<0>},
      {"exact-geometry-1ulp", "the same, one coordinate of one contact nudged by 1 ulp", exact_geometry<1>},
      {"exact-geometry-2ulp", "the same, nudged by 2 ulps", exact_geometry<2>},
      {"exact-geometry-3ulp", "the same, nudged by 3 ulps", exact_geometry<3>},
      {"exact-geometry-4ulp", "the same, nudged by 4 ulps", exact_geometry<4>},
  };
  return g;
}

ContactSet decode_any(WordSource& src, std::string* class_name) {
  const auto& g = generator_classes();
  const auto& cls = g[src.below(static_cast<std::uint32_t>(g.size()))];
  if (class_name) *class_name = cls.name;
  return cls.make(src);
}

}  // namespace fcv::fuzz
