// bench/external_client.cpp — a subprocess client (include/fcv/client.hpp) answering planar batches with the
// textbook cofactor test, for measuring the subprocess protocol's throughput (bench/bench_external.sh; goal: fcv
// drives ≥ 5 M quadruples/s through it). Wrenches in double, precomputed per set (begin_set); FC iff the cofactors
// D0, -D1, D2, -D3 of the four wrenches are all strictly positive or all strictly negative (docs/background.md
// §Cofactors). Also a plain example of the C++ client; tests/python/test_clients_protocol.py drives it.
//   g++ -O2 -std=c++17 -ffp-contract=off -I include bench/external_client.cpp -o external_client
//   usage: external_client [--wrenches]     (--wrenches: report the wrenches with every set answer)
#include <fcv/client.hpp>

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

struct Wrench {
  double fx, fy, t;
};

inline double det3(const Wrench& a, const Wrench& b, const Wrench& c) {
  return a.fx * (b.fy * c.t - b.t * c.fy) - a.fy * (b.fx * c.t - b.t * c.fx) + a.t * (b.fx * c.fy - b.fy * c.fx);
}

inline uint8_t planar_fc(const Wrench& w0, const Wrench& w1, const Wrench& w2, const Wrench& w3) {
  double c0 = det3(w1, w2, w3), c1 = -det3(w0, w2, w3), c2 = det3(w0, w1, w3), c3 = -det3(w0, w1, w2);
  bool pos = c0 > 0 && c1 > 0 && c2 > 0 && c3 > 0, neg = c0 < 0 && c1 < 0 && c2 < 0 && c3 < 0;
  return pos || neg ? fcv::client::kFc : fcv::client::kNotFc;
}

}  // namespace

int main(int argc, char** argv) {
  bool report = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--wrenches") == 0) {
      report = true;
    } else {
      std::fprintf(stderr, "usage: external_client [--wrenches]\n");
      return 2;
    }
  }
  std::vector<Wrench> w;  // the current set's wrenches
  fcv::client::Options o;
  o.begin_set = [&w](const fcv::client::SetView& set) {
    w.resize(set.n);
    for (uint64_t i = 0; i < set.n; ++i) {
      const double* k = set.contact(i);  // px py nx ny
      w[i] = {k[2], k[3], k[0] * k[3] - k[1] * k[2]};
    }
  };
  o.planar = [&w](const fcv::client::SetView&, const uint32_t* quads, size_t count, uint8_t* verdicts) {
    const Wrench* ws = w.data();
    for (size_t q = 0; q < count; ++q) {
      const uint32_t* k = quads + 4 * q;
      verdicts[q] = planar_fc(ws[k[0]], ws[k[1]], ws[k[2]], ws[k[3]]);
    }
  };
  if (report) {
    o.wrenches = [&w](const fcv::client::SetView& set, double* out) {
      for (uint64_t i = 0; i < set.n; ++i) {
        out[3 * i] = w[i].fx;
        out[3 * i + 1] = w[i].fy;
        out[3 * i + 2] = w[i].t;
      }
      return true;
    };
  }
  return fcv::client::serve(o);
}
