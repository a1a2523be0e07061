// harness/external.hpp — declaring external methods (docs/external-methods.md §Declaring a method): the specs
// `plugin:NAME=PATH` and `cmd:NAME=COMMAND`, the keys contract, boundary, dim and arg, and their registration
// (peers/plugin.cpp, peers/subprocess.cpp make the descriptors; register_method adds them to the registry).
#pragma once
#include <string>
#include <vector>

#include "model/method.hpp"
#include "peers/external_method.hpp"

namespace fcv {

// "plugin:NAME=PATH" or "cmd:NAME=COMMAND"; std::invalid_argument with the reason otherwise.
ExternalDecl parse_method_spec(const std::string& spec);
// One declaration key (contract, boundary, dim, arg); std::invalid_argument on an unknown key or value.
void set_declaration(ExternalDecl& d, const std::string& key, const std::string& value);
// Loads or starts the method and registers it; its name must be new.
const Method& register_external(const ExternalDecl& d);
// The command line's --method specs with their --declare NAME:KEY=VALUE,… lines; returns the names, in order.
std::vector<std::string> register_externals(const std::vector<std::string>& specs,
                                            const std::vector<std::string>& declarations, double timeout);

}  // namespace fcv
