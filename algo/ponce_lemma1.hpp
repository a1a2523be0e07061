// algo/ponce_lemma1.hpp — seed 004 §2.5, Lemma 1 (docs/ponce.md §Lemma 1): four vectors u1..u4 of R³ positively
// span R³, in the paper's three equivalent statements, each written as a test of its own. Templated on the scalar:
// double for the faithful float methods (float/ponce_lemma1.cpp), GMP rationals for their exact evaluation
// (exact/ponce_lemma1_exactly.cpp). Contract of each test: decides "positively spans R³" (on planar frictionless
// wrenches, that is force closure of the four contacts: docs/background.md).
//
// The three readings, and the sentence each one takes:
//  * cofactors — statement (2), "no three of the vectors are coplanar, and the zero vector is a strictly positive
//    combination of the four vectors". For four vectors of R³, Σ ξ_i u_i = 0 with the signed 3×3 cofactors
//    ξ1 = det(u2,u3,u4), ξ2 = −det(u1,u3,u4), ξ3 = det(u1,u2,u4), ξ4 = −det(u1,u2,u3); "no three coplanar" is
//    "no cofactor is 0", and then the combination is unique up to scale, so "strictly positive" is "all four
//    cofactors of one sign".
//  * combination — the step of Prop. 2's proof (Appendix A): "we can also write u1 = −Σ ξ'_i u_i where the
//    coefficients ξ'_i are strictly positive". The 3×3 system [u2 u3 u4] ξ' = −u1 is solved by Gaussian elimination
//    with partial pivoting; a zero pivot (u2, u3, u4 coplanar) answers "does not span", otherwise the answer is
//    ξ'_2, ξ'_3, ξ'_4 > 0. (With u2, u3, u4 a basis and every ξ' ≠ 0 no three vectors are coplanar, so this is
//    statement (2) again.)
//  * trihedron — statement (3), "no three of the vectors are coplanar, and the direction opposite to each vector
//    lies in the interior of the trihedron formed by the other three". For each i, with a, b, c the other three in
//    index order and x = −u_i: D = det(a,b,c) ≠ 0 and det(x,b,c), det(a,x,c), det(a,b,x) all of the sign of D
//    (x's coordinates in the basis a, b, c are these determinants over D, Cramer). Sixteen determinants.
// Every determinant is evaluated as a · (b × c), in this order, so the float readings round differently.
//
// No include guard on purpose: like the thesis' algorithms, each translation unit includes it inside its own unnamed
// namespace (docs/architecture.md §Floating point).

template <class T>
struct L1Vec {
  T v[3];
};

template <class T>
inline T l1_det(const L1Vec<T>& a, const L1Vec<T>& b, const L1Vec<T>& c) {
  T x = b.v[1] * c.v[2] - b.v[2] * c.v[1];
  T y = b.v[2] * c.v[0] - b.v[0] * c.v[2];
  T z = b.v[0] * c.v[1] - b.v[1] * c.v[0];
  T s = a.v[0] * x + a.v[1] * y + a.v[2] * z;
  return s;
}

template <class T>
inline int l1_sign(const T& x) {
  return x > T(0) ? 1 : (x < T(0) ? -1 : 0);
}

template <class T>
inline L1Vec<T> l1_neg(const L1Vec<T>& a) {
  return L1Vec<T>{{-a.v[0], -a.v[1], -a.v[2]}};
}

// Statement (2), cofactor signs.
template <class T>
bool lemma1_cofactors(const L1Vec<T> (&u)[4]) {
  const int s1 = l1_sign(l1_det(u[1], u[2], u[3]));
  const int s2 = -l1_sign(l1_det(u[0], u[2], u[3]));
  const int s3 = l1_sign(l1_det(u[0], u[1], u[3]));
  const int s4 = -l1_sign(l1_det(u[0], u[1], u[2]));
  return s1 != 0 && s1 == s2 && s1 == s3 && s1 == s4;
}

// Prop. 2's proof: −u1 as a strictly positive combination of u2, u3, u4 (Gaussian elimination, partial pivoting).
template <class T>
bool lemma1_combination(const L1Vec<T> (&u)[4]) {
  using std::abs;
  // rows r: [u2_r u3_r u4_r | −u1_r]
  T a[3][4];
  for (int r = 0; r < 3; ++r) {
    a[r][0] = u[1].v[r];
    a[r][1] = u[2].v[r];
    a[r][2] = u[3].v[r];
    a[r][3] = -u[0].v[r];
  }
  for (int col = 0; col < 3; ++col) {
    int piv = col;
    for (int r = col + 1; r < 3; ++r)
      if (abs(a[r][col]) > abs(a[piv][col])) piv = r;
    if (a[piv][col] == T(0)) return false;  // u2, u3, u4 coplanar
    if (piv != col)
      for (int k = 0; k < 4; ++k) std::swap(a[piv][k], a[col][k]);
    for (int r = col + 1; r < 3; ++r) {
      const T f = a[r][col] / a[col][col];
      for (int k = col; k < 4; ++k) a[r][k] = a[r][k] - f * a[col][k];
    }
  }
  T x[3];
  for (int r = 2; r >= 0; --r) {
    T s = a[r][3];
    for (int k = r + 1; k < 3; ++k) s = s - a[r][k] * x[k];
    x[r] = s / a[r][r];
  }
  return x[0] > T(0) && x[1] > T(0) && x[2] > T(0);
}

// Statement (3): −u_i in the interior of the trihedron of the other three, for every i.
template <class T>
bool lemma1_trihedron(const L1Vec<T> (&u)[4]) {
  for (int i = 0; i < 4; ++i) {
    const L1Vec<T>* o[3];
    int k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) o[k++] = &u[j];
    const L1Vec<T> x = l1_neg(u[i]);
    const int d = l1_sign(l1_det(*o[0], *o[1], *o[2]));
    if (d == 0) return false;
    if (l1_sign(l1_det(x, *o[1], *o[2])) != d) return false;
    if (l1_sign(l1_det(*o[0], x, *o[2])) != d) return false;
    if (l1_sign(l1_det(*o[0], *o[1], x)) != d) return false;
  }
  return true;
}

enum class L1Reading { Cofactors, Combination, Trihedron };

template <class T>
bool lemma1(L1Reading r, const L1Vec<T> (&u)[4]) {
  switch (r) {
    case L1Reading::Cofactors: return lemma1_cofactors(u);
    case L1Reading::Combination: return lemma1_combination(u);
    case L1Reading::Trihedron: return lemma1_trihedron(u);
  }
  return false;
}

// The planar wrench (n_x, n_y, p_x n_y − p_y n_x) of a contact in the scalar T (docs/background.md).
template <class T>
inline L1Vec<T> l1_planar_wrench(const fcv::Contact& c) {
  const T px(c.p[0]), py(c.p[1]), nx(c.n[0]), ny(c.n[1]);
  T t = px * ny - py * nx;
  return L1Vec<T>{{nx, ny, t}};
}
