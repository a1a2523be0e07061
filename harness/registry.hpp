// harness/registry.hpp — every method fcv knows, in one list (docs/architecture.md §Registry). A method is the
// descriptor of model/method.hpp, made by its file's make_…(); the registry joins a float method to its exact
// evaluation (which lives in exact/, below which float/ cannot see) and nothing else. The harness knows nothing
// about any single method: it runs what a descriptor offers and chooses by tier, contract, domain and tags.
#pragma once
#include <deque>
#include <string>
#include <vector>

#include "model/method.hpp"

namespace fcv {

// The methods, in their order. A deque: a method's address never changes (results point to their methods).
const std::deque<Method>& registry();
const Method* find_method(const std::string& name);  // null when unknown
// Adds a method at the end of the list (a method defined outside the library: a test's toy method, a plugin); its
// name must be new (std::invalid_argument otherwise). Every comparison, campaign and report made afterwards sees
// it like any other, by its tier, domain and tags.
const Method& register_method(Method m);
// The names of methods, in order (what compare() takes).
std::vector<std::string> names_of(const std::vector<const Method*>& ms);
// The domain's judge (the method tagged "judge"): the default oracle of every comparison.
const Method& judge_of(Domain d);
// The available methods of a domain with a tag, in registry order ("" : every tag).
std::vector<const Method*> methods_with(Domain d, const std::string& tag, Tier tier);

}  // namespace fcv
