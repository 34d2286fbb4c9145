// The checks a stored table makes before it is read (`check_columns` of the population and
// archive tables): a column that is missing, or that holds fewer rows than the run's statistics
// count, is damage, named with the column's path.
#pragma once

#include <cstddef>
#include <string_view>

#include "io/h5/group.hpp"

namespace benthic::h5 {

// StoreError "missing: the file is damaged" when `group` has no member `name`.
void require_column(const Group& group, std::string_view name);
// require_column, then StoreError when the column holds fewer than `rows` rows; `counted` names
// what the rows are ("individuals", "archive entries").
void require_column_rows(const Group& group, std::string_view name, std::size_t rows,
                         std::string_view counted);

}  // namespace benthic::h5
