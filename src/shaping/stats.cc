#include "shaping/stats.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace lagea::shaping {

Column StatColumns::add(std::string name) {
  if (find(name) >= 0) fail("metric column '{}' is declared twice", name);
  names_.push_back(std::move(name));
  return static_cast<Column>(names_.size() - 1);
}

Column StatColumns::find(std::string_view name) const {
  auto it = std::ranges::find(names_, name);
  return it == names_.end() ? -1 : static_cast<Column>(it - names_.begin());
}

Stats::Stats(const StatColumns& columns)
    : columns_(&columns), values_(columns.names().size(), NAN) {}

double Stats::get(std::string_view name) const {
  Column c = columns_ ? columns_->find(name) : -1;
  if (c < 0) fail("metric column '{}' is not declared by this method", name);
  return values_[static_cast<size_t>(c)];
}

bool Stats::reported(std::string_view name) const { return !std::isnan(get(name)); }

}  // namespace lagea::shaping
