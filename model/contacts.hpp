// model/contacts.hpp — contacts and contact sets (2D now, 3D-ready).
// A contact is a point p and an inward normal n, both given as IEEE doubles that are taken as exact rationals
// (docs/numbers.md). Normals need not be unit length.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace fcv {

// One contact. dim 2 uses p[0..1], n[0..1]; dim 3 uses all three. Unused coordinates are zero.
struct Contact {
  std::array<double, 3> p{0.0, 0.0, 0.0};
  std::array<double, 3> n{0.0, 0.0, 0.0};
};

struct ContactSet {
  std::string file;     // where it was read from ("" when built in memory)
  std::string object;   // [A-Za-z0-9_.-]+
  int dim = 2;          // 2 or 3
  double mu = 0.0;      // friction coefficient, 0 = frictionless
  std::vector<Contact> contacts;
  std::size_t size() const { return contacts.size(); }
};

// Convenience constructor for planar sets built in code (tests, generators).
ContactSet make_planar(std::string object, const std::vector<std::array<double, 4>>& pxpynxny);

}  // namespace fcv
