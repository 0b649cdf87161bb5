// "Did you mean ...?" for a mistyped name (a subcommand, a config key, a task).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lagea {

// The name in `names` closest to `word` by edit distance (insertions, deletions, substitutions,
// adjacent swaps), if close enough to be a typo: at most 1 edit for words of up to 4 characters,
// else at most a third of the word's length. Empty when none is.
std::string nearest_name(std::string_view word, const std::vector<std::string>& names);

// " (did you mean 'NAME'?)" for nearest_name's answer, or "" when there is none.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& names);

}  // namespace lagea
