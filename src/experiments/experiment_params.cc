#include "experiments/experiment_params.h"

#include <algorithm>

#include "core/error.h"
#include "core/nearest.h"

namespace lagea::experiments {
namespace {

const ExperimentParam* find_param(const std::vector<ExperimentParam>& params,
                                  const std::string& name) {
  for (const auto& p : params) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string value_of(const std::string& spec, const ExperimentParam& p,
                     const std::map<std::string, std::string>& given) {
  if (auto it = given.find(p.name); it != given.end()) return it->second;
  if (p.fallback) return *p.fallback;
  fail("experiment {} needs --param {}=VALUE: {}", spec, p.name, p.about);
}

}  // namespace

std::vector<std::string> param_references(const std::string& text) {
  std::vector<std::string> names;
  for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    size_t close = text.find('}', open);
    if (close == std::string::npos) break;
    names.push_back(text.substr(open + 1, close - open - 1));
  }
  return names;
}

std::vector<std::string> expand_params(const std::string& spec,
                                       const std::vector<ExperimentParam>& params,
                                       const std::map<std::string, std::string>& given,
                                       const std::vector<std::string>& sets) {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  for (const auto& [name, value] : given) {
    if (!find_param(params, name)) {
      fail("experiment {} has no parameter '{}'{}", spec, name, did_you_mean(name, names));
    }
  }
  std::vector<std::string> out;
  for (std::string s : sets) {
    for (const auto& name : param_references(s)) {
      const ExperimentParam* p = find_param(params, name);
      if (!p) fail("experiment {}: '{{{}}}' in '{}' is no declared parameter", spec, name, s);
      const std::string key = "{" + name + "}";
      s.replace(s.find(key), key.size(), value_of(spec, *p, given));
    }
    out.push_back(s);
  }
  return out;
}

std::map<std::string, std::string> parse_param_flags(const std::vector<std::string>& flags) {
  std::map<std::string, std::string> out;
  for (const auto& f : flags) {
    size_t eq = f.find('=');
    if (eq == std::string::npos || eq == 0) fail("--param '{}' is not NAME=VALUE", f);
    out[f.substr(0, eq)] = f.substr(eq + 1);
  }
  return out;
}

}  // namespace lagea::experiments
