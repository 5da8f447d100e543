#pragma once
// Internal: the registry of scalar study settings ("solver.dx") with typed setters from TOML nodes.
#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "slosh/pipeline/study.hpp"

namespace slosh::pipeline::detail {

/// One settable key. `set` throws InputError prefixed with `where` ("paper.toml:12: solver.dx").
struct Field {
  std::string key;
  std::function<void(Study&, const toml::node&, const std::string& where)> set;
  std::function<std::string(const Study&)> get;
};

/// Every scalar setting of the sections study, processing, analytic, solver, periods, outputs.
const std::vector<Field>& fields();
const Field* find_field(const std::string& key);

std::string type_name(const toml::node& n);
double as_double(const toml::node& n, const std::string& where);
long long as_int(const toml::node& n, const std::string& where);
bool as_bool(const toml::node& n, const std::string& where);
std::string as_string(const toml::node& n, const std::string& where);
std::vector<double> as_doubles(const toml::node& n, const std::string& where);

/// "file:line" of a node ("file" if the node has no source).
std::string at(const std::filesystem::path& file, const toml::source_region& src);

/// Sets one field of a synthetic recipe ("magnitude", "seed", ...).
void set_synth_field(SynthRecipe& r, const std::string& key, const toml::node& n, const std::string& where);

}  // namespace slosh::pipeline::detail
