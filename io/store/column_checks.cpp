#include "io/store/column_checks.hpp"

#include <string>

#include "io/h5/store_error.hpp"

namespace benthic::h5 {

void require_column(const Group& group, std::string_view name) {
  if (!group.contains(name))
    throw StoreError(group.file(), group.member_path(name), "missing: the file is damaged");
}

void require_column_rows(const Group& group, std::string_view name, std::size_t rows,
                         std::string_view counted) {
  require_column(group, name);
  const std::size_t stored = group.open_dataset(name).rows();
  if (stored < rows)
    throw StoreError(group.file(), group.member_path(name),
                     "holds " + std::to_string(stored) + " rows where the statistics count " +
                         std::to_string(rows) + " " + std::string(counted) +
                         ": the file is damaged");
}

}  // namespace benthic::h5
