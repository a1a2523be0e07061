// harness/external.cpp — see external.hpp.
#include "harness/external.hpp"

#include <stdexcept>

#include "harness/registry.hpp"

namespace fcv {

namespace {

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ExternalDecl parse_method_spec(const std::string& spec) {
  ExternalDecl d;
  const auto colon = spec.find(':');
  const auto eq = spec.find('=');
  if (colon == std::string::npos || eq == std::string::npos || eq < colon)
    throw std::invalid_argument("--method '" + spec + "': expected plugin:NAME=PATH or cmd:NAME=COMMAND");
  d.kind = spec.substr(0, colon);
  d.name = spec.substr(colon + 1, eq - colon - 1);
  d.target = spec.substr(eq + 1);
  d.origin = "--method";
  if (d.kind != "plugin" && d.kind != "cmd")
    throw std::invalid_argument("--method '" + spec + "': unknown kind '" + d.kind + "' (plugin or cmd)");
  if (!valid_name(d.name))
    throw std::invalid_argument("--method '" + spec + "': the name '" + d.name +
                                "' must be 1-64 letters, digits, '-', '_' or '.'");
  if (d.target.empty()) throw std::invalid_argument("--method '" + spec + "': nothing after '='");
  return d;
}

void set_declaration(ExternalDecl& d, const std::string& key, const std::string& value) {
  const std::string who = "method '" + d.name + "': ";
  const std::string v = lower(value);
  if (key == "contract") {
    if (v == "decides-fc") d.contract = Contract::DecidesFC;
    else if (v == "necessary") d.contract = Contract::Necessary;
    else if (v == "sufficient") d.contract = Contract::Sufficient;
    else throw std::invalid_argument(who + "contract '" + value + "' (decides-fc, necessary or sufficient)");
  } else if (key == "boundary") {
    if (v == "not-fc") d.boundary = Boundary::NotFC;
    else if (v == "fc") d.boundary = Boundary::FC;
    else if (v == "either") d.boundary = Boundary::Either;
    else throw std::invalid_argument(who + "boundary '" + value + "' (not-fc, fc or either)");
  } else if (key == "dim") {
    if (v == "2") d.dim = 2;
    else if (v == "3") d.dim = 3;
    else throw std::invalid_argument(who + "dim '" + value + "' (2 or 3)");
  } else if (key == "arg") {
    d.arg = value;
  } else {
    throw std::invalid_argument(who + "unknown key '" + key + "' (contract, boundary, dim, arg)");
  }
}

const Method& register_external(const ExternalDecl& d) {
  if (find_method(d.name))
    throw std::invalid_argument("method '" + d.name + "': the name is taken (fcv methods lists the built-in ones)");
  return register_method(d.kind == "plugin" ? make_plugin_method(d) : make_command_method(d));
}

std::vector<std::string> register_externals(const std::vector<std::string>& specs,
                                            const std::vector<std::string>& declarations, double timeout) {
  std::vector<ExternalDecl> ds;
  for (const auto& s : specs) {
    ds.push_back(parse_method_spec(s));
    ds.back().timeout = timeout;
  }
  for (const auto& line : declarations) {
    const auto colon = line.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--declare '" + line + "': expected NAME:KEY=VALUE[,KEY=VALUE...]");
    const std::string name = line.substr(0, colon);
    ExternalDecl* d = nullptr;
    for (auto& x : ds)
      if (x.name == name) d = &x;
    if (!d) throw std::invalid_argument("--declare '" + line + "': no --method declares '" + name + "'");
    std::string rest = line.substr(colon + 1);
    std::size_t i = 0;
    while (i <= rest.size()) {
      const auto comma = rest.find(',', i);
      const std::string kv = rest.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--declare '" + line + "': '" + kv + "' is not KEY=VALUE");
      set_declaration(*d, kv.substr(0, eq), kv.substr(eq + 1));
      if (comma == std::string::npos) break;
      i = comma + 1;
    }
  }
  std::vector<std::string> names;
  for (const auto& d : ds) {
    for (const auto& n : names)
      if (n == d.name) throw std::invalid_argument("method '" + d.name + "' is declared twice");
    names.push_back(register_external(d).name());
  }
  return names;
}

}  // namespace fcv
