// The scalars a method reports for the metrics log. A method declares its columns when it is
// built and reports through the handles it got, so it cannot report a column it did not declare
// and the log's header is known before the first update.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lagea::shaping {

using Column = int;  // a handle from StatColumns::add

class StatColumns {
 public:
  // Declares a column; throws lagea::Error for a repeated name.
  Column add(std::string name);
  const std::vector<std::string>& names() const { return names_; }
  // Handle of `name`, -1 if not declared.
  Column find(std::string_view name) const;

 private:
  std::vector<std::string> names_;
};

// One update's values, one per declared column, NaN where not reported.
class Stats {
 public:
  Stats() = default;
  explicit Stats(const StatColumns& columns);

  void set(Column column, double value) { values_.at(static_cast<size_t>(column)) = value; }
  std::span<const double> values() const { return values_; }
  // The value of a declared column by name (NaN if not reported this update); throws
  // lagea::Error for a name the method did not declare.
  double get(std::string_view name) const;
  bool reported(std::string_view name) const;

 private:
  const StatColumns* columns_ = nullptr;
  std::vector<double> values_;
};

}  // namespace lagea::shaping
