// An experiment's parameters: what a spec needs from the user at run time, e.g. the endpoint of
// an external model (a VLM server, an embeddings server) that no repository file can hold. A
// spec declares each under [params.NAME] (`about`: what to pass; `default`: where one makes
// sense) and writes `{NAME}` in its --set overrides; `lagea experiment run --param NAME=VALUE`
// fills them in. A parameter without a default must be given: the run is refused naming it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lagea::experiments {

struct ExperimentParam {
  std::string name;
  std::string about;                    // what to pass (shown by `list` and by a refusal)
  std::optional<std::string> fallback;  // the default; none: the user must give it
};

// The names `{NAME}` in `text` refers to.
std::vector<std::string> param_references(const std::string& text);
// `sets` with every `{NAME}` replaced by its value: `given`'s, else the parameter's default.
// Throws lagea::Error for a given name the spec does not declare (with the nearest) and for a
// required parameter not given (naming it and what to pass).
std::vector<std::string> expand_params(const std::string& spec,
                                       const std::vector<ExperimentParam>& params,
                                       const std::map<std::string, std::string>& given,
                                       const std::vector<std::string>& sets);
// "NAME=VALUE" strings as a map; throws lagea::Error for one without '='.
std::map<std::string, std::string> parse_param_flags(const std::vector<std::string>& flags);

}  // namespace lagea::experiments
