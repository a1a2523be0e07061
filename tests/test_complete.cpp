// tests/test_complete.cpp — the certified 3D oracle `complete`: hand-built grasps with known verdicts (antipodal
// pairs whose cones exactly touch, two- and three-contact grasps, coplanar contacts, contacts on one face, μ = 0,
// huge μ), certificates that fail when tampered with, agreement with the exact LP at μ = 0, and agreement with the
// inscribed pyramids linearized-m as m grows (inner approximations: never FC where complete says not FC; fewer
// misses as m doubles).
#include <gtest/gtest.h>

#include "python_checker.hpp"

#include <cmath>

#include "harness/compare.hpp"
#include "peers/linearized.hpp"
#include "model/contacts_io.hpp"
#include "model/exact_number.hpp"
#include "model/sample.hpp"
#include "oracle/complete.hpp"
#include "oracle/positive_span_lp.hpp"

using namespace fcv;


namespace {

struct Builder {
  ContactSet cs;
  explicit Builder(double mu) {
    cs.dim = 3;
    cs.mu = mu;
    cs.object = "hand-built";
  }
  Builder& add(double px, double py, double pz, double nx, double ny, double nz) {
    Contact c;
    c.p = {px, py, pz};
    c.n = {nx, ny, nz};
    cs.contacts.push_back(c);
    return *this;
  }
};

std::vector<std::uint32_t> all(const ContactSet& cs) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < cs.size(); ++i) v.push_back(i);
  return v;
}

// complete's verdict on the first four contacts; its certificate re-verified by scripts/check_certificates.py
orc::Certificate decide(const ContactSet& cs) {
  const orc::CompleteOracle o(cs);
  const auto idx = all(cs);
  orc::Certificate c = o.decide(idx);
  if (cs.size() == 4) {
    const auto pc = fcv::testing_support::python_check_certificates(cs, {Quad{0, 1, 2, 3}});
    EXPECT_EQ(pc.status, 0) << verdict_name(c.verdict) << ": " << pc.output;
    EXPECT_EQ(pc.fc, c.verdict == Verdict::FC ? 1u : 0u);
  }
  return c;
}

// Three contacts on the equator of a sphere centred at c, normals towards the centre.
Builder equator(double mu, double cx = 0.1, double cy = -0.2, double cz = 0.3) {
  Builder b(mu);
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0944 * k;  // about 120°, rounded: the contacts need not be exact
    const double x = std::cos(a), y = std::sin(a);
    b.add(cx + x, cy + y, cz, -x, -y, 0);
  }
  return b;
}

}  // namespace

TEST(Complete, AntipodalPairWhoseConesExactlyTouchIsNotFC) {
  // μ = 3/4 and the line p1p2 = (3, 0, 4) is at exactly atan(3/4) from both normals: the only equilibria are on
  // the cone boundaries. Two contacts never reach rank 6: the certificate is the moment about their line.
  Builder b(0.75);
  b.add(0, 0, 0, 0, 0, 1).add(3, 0, 4, 0, 0, -1);
  const auto c = decide(b.cs);
  EXPECT_EQ(c.verdict, Verdict::NotFC);
  EXPECT_EQ(c.stage, "collinear");
  // With two more such pairs turned by 90° about z, the cones of each pair still just touch.
  b.add(0, 1, 0, 0, 0, 1).add(0, 4, 4, 0, 0, -1);
  const auto c4 = decide(b.cs);
  EXPECT_NE(c4.verdict, Verdict::Undecided);  // decided, and its certificate checked (decide() above)
}

TEST(Complete, TwoContactGraspsAreNeverFC) {
  SplitMix64 rng(3);
  for (int t = 0; t < 50; ++t) {
    Builder b(1.0 + rng.unit());
    b.add(rng.unit(), rng.unit(), rng.unit(), 0, 0, 1).add(rng.unit(), rng.unit(), 1 + rng.unit(), 0, 0, -1);
    const auto c = decide(b.cs);
    EXPECT_EQ(c.verdict, Verdict::NotFC);
  }
}

TEST(Complete, ThreeContactGrasps) {
  // Equal squeezing normal forces balance exactly, strictly inside the cones, points not collinear: FC for any μ > 0.
  for (double mu : {0.01, 0.17632698070846498, 1.0}) {
    const auto c = decide(equator(mu).cs);
    EXPECT_EQ(c.verdict, Verdict::FC) << mu;
  }
  // Three contacts on one face: every force pushes along +z.
  Builder f(0.5);
  f.add(0, 0, 0, 0, 0, 1).add(1, 0, 0, 0, 0, 1).add(0, 1, 0, 0, 0, 1);
  EXPECT_EQ(decide(f.cs).verdict, Verdict::NotFC);
  // Three collinear contacts: rank 5.
  Builder l(0.5);
  l.add(0, 0, 0, 1, 0, 0).add(1, 1, 1, -1, 0, 0).add(2, 2, 2, 0, 1, 0);
  const auto cl = decide(l.cs);
  EXPECT_EQ(cl.verdict, Verdict::NotFC);
  EXPECT_EQ(cl.stage, "collinear");
}

TEST(Complete, CoplanarContacts) {
  // Four contacts in the plane z = 0.25 squeezing a disc (normals in the plane): an interior equilibrium exists
  // (two squeezing pairs), so FC; the inscribed 16-edge pyramid agrees.
  Builder b(0.2);
  b.add(1, 0, 0.25, -1, 0, 0).add(-1, 0, 0.25, 1, 0, 0).add(0, 1, 0.25, 0, -1, 0).add(0, -1, 0.25, 0, 1, 0);
  EXPECT_EQ(decide(b.cs).verdict, Verdict::FC);
  EXPECT_TRUE(linearized_fc(b.cs, all(b.cs), 16, true));
  // The same points with every normal pointing the same way round the disc (a pinwheel): no equilibrium.
  Builder w(0.2);
  w.add(1, 0, 0.25, 0, 1, 0).add(-1, 0, 0.25, 0, -1, 0).add(0, 1, 0.25, -1, 0, 0).add(0, -1, 0.25, 1, 0, 0);
  EXPECT_EQ(decide(w.cs).verdict, Verdict::NotFC);
}

TEST(Complete, ContactsOnOneFace) {
  Builder b(0.3);
  b.add(0, 0, 0, 0, 0, 2).add(1, 0.5, 0, 0, 0, 2).add(0.2, 1, 0, 0, 0, 2).add(0.7, 0.7, 0, 0, 0, 2);
  const auto c = decide(b.cs);
  ASSERT_EQ(c.verdict, Verdict::NotFC);
  // Tampering: the opposite direction is not a certificate.
  orc::Certificate bad = c;
  for (auto& x : bad.direction) x = -x;
  EXPECT_FALSE(orc::CompleteOracle(b.cs).valid(all(b.cs), bad));
}

TEST(Complete, TamperedFCCertificatesFail) {
  const Builder b = equator(0.5);
  const orc::CompleteOracle o(b.cs);
  const auto idx = all(b.cs);
  const auto c = o.decide(idx);
  ASSERT_EQ(c.verdict, Verdict::FC);
  orc::Certificate t = c;
  t.forces[0][0] += mpq_class(1, 1000000);  // breaks Σ f = 0
  EXPECT_FALSE(o.valid(idx, t));
  t = c;
  t.forces[1] = {mpq_class(0), mpq_class(0), mpq_class(0)};  // on the apex, not inside the cone
  EXPECT_FALSE(o.valid(idx, t));
  t = c;
  t.verdict = Verdict::NotFC;  // an FC grasp has no separating direction: the zero vector does not count
  EXPECT_FALSE(o.valid(idx, t));
}

TEST(Complete, FrictionlessAgreesWithTheExactLP) {
  // μ = 0: the cones are rays; FC ⇔ the k normal wrenches positively span R⁶ (needs k ≥ 7): exact LP, independent.
  SplitMix64 rng(11);
  int fc = 0, not_fc = 0;
  for (int t = 0; t < 120; ++t) {
    Builder b(0.0);
    const int k = 4 + static_cast<int>(rng.next() % 7);  // 4..10 contacts on the faces of [-1, 1]³
    for (int i = 0; i < k; ++i) {
      const int face = static_cast<int>(rng.next() % 6), axis = face / 2;
      const double side = face % 2 ? 1.0 : -1.0;
      double p[3] = {2 * rng.unit() - 1, 2 * rng.unit() - 1, 2 * rng.unit() - 1}, n[3] = {0, 0, 0};
      p[axis] = side;
      n[axis] = -side;
      b.add(p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    const auto c = decide(b.cs);
    ASSERT_NE(c.verdict, Verdict::Undecided);
    std::vector<std::vector<mpq_class>> w;
    for (const auto& x : b.cs.contacts) {
      const mpq_class p0 = exact_q(x.p[0]), p1 = exact_q(x.p[1]), p2 = exact_q(x.p[2]);
      const mpq_class n0 = exact_q(x.n[0]), n1 = exact_q(x.n[1]), n2 = exact_q(x.n[2]);
      w.push_back({n0, n1, n2, p1 * n2 - p2 * n1, p2 * n0 - p0 * n2, p0 * n1 - p1 * n0});
    }
    EXPECT_EQ(c.verdict == Verdict::FC, orc::positively_spans(w, 6)) << "k = " << k;
    (c.verdict == Verdict::FC ? fc : not_fc)++;
  }
  EXPECT_GT(fc, 0);  // both answers occur, so the agreement means something
  EXPECT_GT(not_fc, 0);
}

TEST(Complete, HugeFriction) {
  // μ = 10⁶: nearly half-spaces. Two squeezing pairs on opposite faces: FC; four on one face: still not FC.
  Builder b(1e6);
  b.add(0.1, 0.2, 1, 0, 0, -1).add(-0.3, 0.1, -1, 0, 0, 1).add(1, -0.2, 0.3, -1, 0, 0).add(-1, 0.4, -0.1, 1, 0, 0);
  EXPECT_EQ(decide(b.cs).verdict, Verdict::FC);
  Builder f(1e6);
  f.add(0, 0, 0, 0, 0, 1).add(1, 0, 0, 0, 0, 1).add(0, 1, 0, 0, 0, 1).add(1, 1, 0, 0, 0, 1);
  EXPECT_EQ(decide(f.cs).verdict, Verdict::NotFC);
  // Coordinates with tiny and huge exponents are only data: the same grasp scaled by 2^-500 keeps its verdict.
  Builder s(0.5);
  for (const auto& c : equator(0.5).cs.contacts)
    s.add(std::ldexp(c.p[0], -500), std::ldexp(c.p[1], -500), std::ldexp(c.p[2], -500), c.n[0], c.n[1], c.n[2]);
  EXPECT_EQ(decide(s.cs).verdict, Verdict::FC);
}

TEST(Complete, AgreesWithLinearizedPyramidsAsTheyGrow) {
  // Corpus grasps: the inscribed pyramid (edges at 256 bits, torques exact) is an inner approximation, so it never
  // says FC where complete says not FC; 4 ⊂ 8 ⊂ 16 ⊂ 32 edges, so its misses can only shrink.
  for (const char* obj : {"sphere", "cube", "cylinder"}) {
    const ContactSet cs = read_contacts_file(std::string(FCV_SOURCE_DIR) + "/corpus/3d/" + obj + ".contacts");
    const orc::CompleteOracle o(cs);
    const auto qs = sample_quads(static_cast<std::uint32_t>(cs.size()), 60, 5);
    int prev_missed = 1 << 30, fc = 0;
    for (int m : {4, 8, 16, 32}) {
      int missed = 0;
      for (const auto& q : qs) {
        const std::vector<std::uint32_t> idx{q[0], q[1], q[2], q[3]};
        const Verdict v = o.decide(idx).verdict;
        ASSERT_NE(v, Verdict::Undecided) << obj;
        const bool lin = linearized_fc(cs, idx, m, true);
        if (v == Verdict::NotFC) {
          EXPECT_FALSE(lin) << obj << " m = " << m;
        }
        if (v == Verdict::FC && !lin) ++missed;
        if (m == 4 && v == Verdict::FC) ++fc;
      }
      EXPECT_LE(missed, prev_missed) << obj << " m = " << m;
      prev_missed = missed;
    }
    EXPECT_GT(fc, 0) << obj;
    EXPECT_LE(prev_missed * 10, fc) << obj << ": the 32-edge pyramid should find at least 90% of the FC grasps";
  }
}

TEST(Complete, ExtremeExponentsNeitherCrashNorLie) {
  // Found by fuzz_spatial_differential (exponents class): directions beyond the double range used to reach an exact
  // conversion of a non-finite double (SIGFPE). Now the grasp is decided with a valid certificate or left undecided.
  Builder b(0.5);
  b.add(0x1p+593, 0x1.cp+595, -0x1.7p+595, 0, -0x1p-581, 0)
      .add(0x1.8p+594, 0, 0, -0x1p-79, 0x1p-80, -0x1p-80)
      .add(0x1.cp+595, -0x1.8p+594, -0x1p+594, 0, 0, -0x1p+281)
      .add(0x1.4p+595, -0x1.2p+596, -0x1.8p+594, 0, 0x1p-532, 0);
  const orc::CompleteOracle o(b.cs);
  const auto c = o.decide(all(b.cs));
  const auto pc = fcv::testing_support::python_check_certificates(b.cs, {Quad{0, 1, 2, 3}});
  EXPECT_EQ(pc.status, 0) << pc.output;  // decided with a valid certificate, or undecided (counted, allowed)
}

TEST(Complete, BadlyScaledMarginalGraspFoundByTheFuzzer) {
  // fuzz_spatial_differential, class mirrored-repeated, μ = 1, coordinates near 2^45: complete (which decides badly
  // scaled grasps on a power-of-two rescaled copy, certificate mapped back) certifies not FC by the marginal
  // projection; its certificate must hold on the input itself. The 8-edge pyramid built at 256 bits and decided by
  // the exact LP is then not a safe inner approximation (its rounded edges may stick out of the cones by 1e-256, and
  // a marginal grasp has u_i = 0 on whole cones), which is why the fuzz targets compare it only with strict
  // certificates; its answer here is recorded, not asserted.
  const double a = 0x1.2c2c2c2c2c2c2p+45, b = 0x1.2c2c2c2c2c2ffp+45;
  ContactSet cs;
  cs.dim = 3;
  cs.mu = 1;
  cs.object = "fuzz-marginal";
  cs.contacts = {Contact{{-a, -a, -a}, {-a, -a, -a}}, Contact{{-a, -a, -b}, {-1, -1, 0}},
                 Contact{{-a, -a, b}, {-1, -1, -0.0}}, Contact{{a, -a, -b}, {1, -1, 0}},
                 Contact{{a, -a, -b}, {1, -1, 0}}};
  const orc::CompleteOracle o(cs);
  const std::vector<std::uint32_t> idx{0, 1, 2, 4};
  const orc::Certificate c = o.decide(idx);
  EXPECT_EQ(c.verdict, Verdict::NotFC);
  const auto pc = fcv::testing_support::python_check_certificates(cs, {Quad{0, 1, 2, 4}});
  EXPECT_EQ(pc.status, 0) << pc.output;
  EXPECT_EQ(pc.not_fc, 1u);
  std::printf("[complete] fuzz marginal grasp: %s (stage %s); 8-edge pyramid at 256 bits + exact LP: %s\n",
              verdict_name(c.verdict), c.stage.c_str(), linearized_fc(cs, idx, 8, true) ? "FC" : "not FC");
}
