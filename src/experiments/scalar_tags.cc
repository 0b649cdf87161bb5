#include "experiments/scalar_tags.h"

#include <array>

namespace lagea::experiments {
namespace {

enum class Match { exact, prefix, suffix };

// A `tag` ending in '/' is a namespace: the column's name goes after it, less a matched prefix.
// Any other tag is the whole tag.
struct TagRule {
  Match match;
  std::string_view text;
  std::string_view tag;
};

// metrics.csv, first match wins; a column no rule matches is one of the method's statistics.
constexpr std::array kMetricsRules = {
    TagRule{Match::exact, "return", "charts/episodic_return"},
    TagRule{Match::exact, "length", "charts/episodic_length"},
    TagRule{Match::exact, "sps", "charts/SPS"},
    TagRule{Match::exact, "success", "charts/"},
    TagRule{Match::exact, "success_any", "charts/"},
    TagRule{Match::exact, "episode", "charts/"},
    TagRule{Match::exact, "diverged", "charts/"},
    TagRule{Match::exact, "critic_loss", "losses/qf_loss"},
    TagRule{Match::exact, "q", "losses/qf_values"},
    TagRule{Match::exact, "actor_loss", "losses/"},
    TagRule{Match::exact, "alpha_loss", "losses/"},
    TagRule{Match::exact, "alpha", "losses/"},
    TagRule{Match::exact, "entropy", "losses/"},
    TagRule{Match::prefix, "fb_", "feedback/"},
    TagRule{Match::prefix, "loss_", "alignment/"},  // the projection heads' losses
    TagRule{Match::prefix, "cos_", "alignment/"},   // similarities of the projected embeddings
    TagRule{Match::exact, "discrimination_gap", "alignment/"},
    TagRule{Match::prefix, "time_", "time/"},  // per-stage wall-clock columns
    TagRule{Match::suffix, "_ms", "time/"},
    TagRule{Match::suffix, "_s", "time/"},
};
constexpr std::string_view kMethodNamespace = "shaping/";

bool matches(const TagRule& r, std::string_view column) {
  switch (r.match) {
    case Match::exact:
      return column == r.text;
    case Match::prefix:
      return column.starts_with(r.text);
    case Match::suffix:
      return column.ends_with(r.text);
  }
  return false;
}

std::string apply(const TagRule& r, std::string_view column) {
  if (!r.tag.ends_with('/')) return std::string(r.tag);
  if (r.match == Match::prefix) column.remove_prefix(r.text.size());
  return std::string(r.tag) + std::string(column);
}

}  // namespace

std::string scalar_tag(CsvLogKind log, std::string_view column) {
  if (column == "step") return "";
  if (column.find('/') != std::string_view::npos) return std::string(column);  // already a tag
  if (log == CsvLogKind::eval) return std::string(kEvalNamespace) + std::string(column);
  for (const TagRule& r : kMetricsRules) {
    if (matches(r, column)) return apply(r, column);
  }
  return std::string(kMethodNamespace) + std::string(column);
}

}  // namespace lagea::experiments
