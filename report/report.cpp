// report/report.cpp — see report.hpp: compute (report/compute.cpp), render (report/render_*.cpp), write.
#include "report/report.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "peers/python_peer.hpp"
#include "report/report_result.hpp"

namespace fcv {

std::string run_report(const std::vector<ContactSet>& objects, const std::vector<ContactSet>& objects3d,
                       const ReportOptions& opt, const std::vector<ExactVariant>& exact2d,
                       const std::vector<ExactVariant>& exact3d) {
  const report::ReportResult r = report::compute_report(objects, objects3d, opt, exact2d, exact3d);
  if (opt.sharded) {  // one shard: its partial result instead of the report (docs/sharding.md §Report shards)
    std::ofstream f(opt.partial, std::ios::binary);
    f << report::report_partial_json(r, objects, exact2d, objects3d);
    if (!f) throw std::runtime_error("cannot write " + opt.partial);
    return {};
  }
  const std::string md = report::render_markdown(r) + report::extras_markdown(r) + report::ponce_markdown(r), json = report::render_json(r);
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = opt.out_dir + "/" + name;
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path);
  };
  write("report.md", md);
  write("report.json", json);
  if (opt.pictures) {  // the pictures beside report.md (docs/cli.md §Pictures)
    write("plots.json", report::plots_json(report::report_plots(r, objects, objects3d)));
    std::fflush(stdout);
    if (run_peer_script("fcv_plots.py", {opt.out_dir + "/plots.json", "--out", opt.out_dir}) != 0)
      throw std::runtime_error("scripts/fcv_plots.py failed on " + opt.out_dir + "/plots.json");
  }
  return md;
}

}  // namespace fcv
