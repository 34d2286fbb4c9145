// The experimental conditions of the paper (SPEC.md §7, "Conditions"), in one table: what a run
// maximises, which behaviour descriptor its evaluations measure and store, which one novelty
// compares and its archive threshold. Every other place (job validation, the store, the farm,
// `benthic plan`, export's column names) reads this table; a new condition is one row.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/world/descriptors.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

enum class Objective { survival, novelty };

// One row of the table of conditions.
struct ConditionRow {
  std::string_view name;
  bool novelty = false;  // objectives: survival, and novelty when true
  // What its evaluations measure and its run file stores (the survival condition stores Nm0, so
  // that every run keeps a small behaviour summary); novelty compares it.
  Descriptor measured = Descriptor::none;
  double NoveltyParams::*threshold = nullptr;  // novelty above it enters the archive
};

// Every condition, in the order the job file's documentation lists them.
std::span<const ConditionRow> condition_rows();

// The row of that name; nullptr when there is none.
const ConditionRow* find_condition(std::string_view name);

// "survival, nm0, nm1, nm2": the names of every condition, for messages.
std::string condition_names();

// A condition with the parameters of a job: what Run, selection and novelty use.
struct Condition {
  std::string name;
  std::vector<Objective> objectives;         // {survival} or {survival, novelty}
  Descriptor descriptor = Descriptor::none;  // what its evaluations measure and store
  double archive_threshold = 0.0;  // novelty above it enters the archive (novelty runs only)
  bool novelty = false;

  bool uses_novelty() const { return novelty; }
};

// The condition of that name, with its threshold from `novelty`. Throws std::invalid_argument
// naming the valid conditions when `name` is none of the table's.
Condition parse_condition(std::string_view name, const NoveltyParams& novelty);

// The number of values of every descriptor a run of `condition` stores, for the world's
// descriptor parameters (0 for an unknown condition).
std::size_t stored_descriptor_dimension(std::string_view condition, const DescriptorParams& params);

}  // namespace benthic
