// cli/cmd_campaign.cpp — `fcv campaign report|fuzz|gate …` (docs/campaigns.md): hands the whole command line to the
// Python driver `python -m fcv.campaign` (python/fcv/campaign.py: Dask, checkpoints, the merge), with this fcv as
// the executable its shards run and the source tree's python/ on PYTHONPATH.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "peers/python_peer.hpp"

namespace fcv::cli {

namespace {

int run_campaign(const std::vector<std::string>& args) {
  char self[PATH_MAX];
  const ssize_t k = readlink("/proc/self/exe", self, sizeof self - 1);
  if (k <= 0) throw UsageError("campaign: cannot find this fcv's own path (/proc/self/exe)");
  self[k] = '\0';
  setenv("FCV_BIN", self, 1);
  std::string path = python_package_dir();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  setenv("PYTHONPATH", path.c_str(), 1);
  const std::string py = peer_python();
  std::vector<std::string> argv_s = {py, "-m", "fcv.campaign"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  execv(py.c_str(), argv.data());
  std::fprintf(stderr, "fcv: campaign: cannot run %s: %s (FCV_PYTHON names the Python with dask)\n", py.c_str(),
               std::strerror(errno));
  return 2;
}

}  // namespace

void add_campaign(CLI::App& app, Commands& c) {
  CLI::App* s = app.add_subcommand("campaign", "a report, fuzz or gate run in shards on Dask workers, resumable from "
                                               "a checkpoint (docs/campaigns.md)");
  s->prefix_command();  // every argument goes to the driver, --help included
  s->set_help_flag();
  c.runners["campaign"] = [s] { return run_campaign(s->remaining()); };
}

}  // namespace fcv::cli
