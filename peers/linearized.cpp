// peers/linearized.cpp — see spatial.hpp.
#include "peers/linearized.hpp"

#include <mpfr.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "algo/linearized_cone.hpp"
#include "model/exact_number.hpp"
#include "oracle/positive_span_lp.hpp"
#include "peers/qhull6_8.hpp"
#include "support/parallel.hpp"

namespace fcv {

namespace {
namespace bmp = boost::multiprecision;
using Mp256 = bmp::number<bmp::mpfr_float_backend<256, bmp::allocate_stack>, bmp::et_off>;  // 852 bits, limbs on the stack

mpq_class q_of(double x) { return exact_q(x); }
mpq_class q_of(const Mp256& x) {
  mpq_class q;
  mpfr_get_q(q.get_mpq_t(), x.backend().data());
  return q;
}

// The peer: edges and torques in double, the double wrenches taken as exact rationals, decided by the exact LP.
// The reference (high precision): edges at 852 bits (mpfr_float_backend<256> counts decimal digits), converted to
// rationals, torques p × e computed exactly — so every edge wrench is exactly a force on the line through its
// contact (only the edge directions carry a 2^-852 rounding). What persists there is the linearization itself. Not FC / FC, or Failed when a double edge
// is not finite (|n|² overflowing, or underflowing to 0, in the normalisation of a normal of magnitude beyond
// 2^±511): the peer fails ("not FC", counted apart) rather than handing NaN to GMP (mpq_set_d raises SIGFPE).
template <class T>
Verdict linearized_status(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool exact_torque) {
  std::vector<std::vector<mpq_class>> v;
  for (auto i : idx) {
    std::vector<flt::Wrench6<T>> w;
    flt::friction_edge_wrenches<T>(cs.contacts[i], cs.mu, m, w);
    const mpq_class p[3] = {exact_q(cs.contacts[i].p[0]), exact_q(cs.contacts[i].p[1]), exact_q(cs.contacts[i].p[2])};
    for (const auto& x : w) {
      std::vector<mpq_class> r;
      for (const auto& c : x) {
        if constexpr (std::is_same_v<T, double>)
          if (!std::isfinite(c)) return Verdict::Failed;
        r.push_back(q_of(c));
      }
      if (exact_torque) {
        r[3] = p[1] * r[2] - p[2] * r[1];
        r[4] = p[2] * r[0] - p[0] * r[2];
        r[5] = p[0] * r[1] - p[1] * r[0];
      }
      v.push_back(std::move(r));
    }
  }
  return orc::positively_spans(v, 6) ? Verdict::FC : Verdict::NotFC;
}
template <class T>
bool linearized_at(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool exact_torque) {
  return linearized_status<T>(cs, idx, m, exact_torque) == Verdict::FC;
}

std::vector<std::uint32_t> as_vec(const Quad& q) { return {q[0], q[1], q[2], q[3]}; }

Method spatial_peer(std::string name, std::string source, BatchDecide decide, bool can_fail, Failure failure) {
  Method m;
  m.info = {std::move(name), Tier::Float, Contract::DecidesFC, Domain::SpatialFrictional, std::move(source),
            {"spatial-float", "peer"}};
  m.decide = std::move(decide);
  m.can_fail = can_fail;
  m.failure = failure;
  return m;
}
}  // namespace

bool linearized_fc(const ContactSet& cs, const std::vector<std::uint32_t>& idx, int m, bool high_precision) {
  return high_precision ? linearized_at<Mp256>(cs, idx, m, true) : linearized_at<double>(cs, idx, m, false);
}

bool linearized_exactly(const ContactSet& cs, const Quad& q, int m) { return linearized_at<Mp256>(cs, as_vec(q), m, true); }

Method make_linearized(int edges) {
  const std::string name = "linearized-" + std::to_string(edges);
  const std::string source = edges == 4 ? "inscribed 4-edge pyramid (GraspIt!/Dex-Net/OpenRAVE), double edges, exact LP"
                                        : "inscribed " + std::to_string(edges) + "-edge pyramid, double edges, exact LP";
  Method m = spatial_peer(name, source, [edges](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.assign(qs.size(), Verdict::NotFC);
    parallel_for(qs.size(), [&](std::size_t i) { out[i] = linearized_status<double>(cs, as_vec(qs[i]), edges, false); });
  }, true, Failure::SolverFailed);
  m.info.tags.push_back("linearized");
  m.exactly = [edges](const ContactSet& cs, const Quad& q) { return linearized_exactly(cs, q, edges); };
  m.persists_label = "linearization";
  return m;
}

Method make_qhull6_8() {
  Method m = spatial_peer("qhull6-8",
                          "GraspIt! src/gws.cpp: 8-edge wrenches, qhull 'Pp n Qx C-0.0001' in R^6, no offset > 0",
                          [](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
                            out.assign(qs.size(), Verdict::NotFC);
                            parallel_for(qs.size(), [&](std::size_t i) { out[i] = flt::qhull6_8_status(cs, as_vec(qs[i])); });
                          },
                          true, Failure::HullFailed);
  m.info.tags.push_back("linearized");
  m.exactly = [](const ContactSet& cs, const Quad& q) { return linearized_exactly(cs, q, 8); };
  m.persists_label = "linearization";
  return m;
}

}  // namespace fcv
