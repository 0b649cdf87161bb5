// Where a column of metrics.csv or eval.csv appears in TensorBoard: a tag in the namespaces users
// of CleanRL-style logs know (charts/, losses/, shaping/, alignment/, feedback/, time/, eval/),
// chosen by a small rule table rather than per column, so a column added later lands under a
// sensible namespace without an edit here.
#pragma once

#include <string>
#include <string_view>

namespace lagea::experiments {

enum class CsvLogKind { metrics, eval };

// Every eval.csv column is tagged in this namespace, and no metrics.csv column is.
inline constexpr std::string_view kEvalNamespace = "eval/";

// The tag of `column`; "" for the step column, which is the events' step, not a scalar.
std::string scalar_tag(CsvLogKind log, std::string_view column);

}  // namespace lagea::experiments
