#include "io/store/population_table.hpp"

#include <string>

#include "io/h5/attribute.hpp"
#include "io/h5/store_error.hpp"
#include "io/store/column_checks.hpp"

namespace benthic::h5 {
namespace {

// Which of a genome's three protein lists a protein row belongs to.
enum class ProteinKind : std::int8_t { input, output, regulatory };
const std::vector<std::string> kKindNames{"input", "output", "regulatory"};
constexpr const char* kIndividuals = "individuals";
constexpr const char* kProteins = "proteins";

std::vector<std::string> operator_names() {
  std::vector<std::string> names;
  for (const auto& [name, value] : enum_names(Operator{})) {
    // The stored value is the enum's own; the names list is indexed by it.
    if (static_cast<std::size_t>(value) != names.size())
      throw std::logic_error("Operator's names must be listed in value order");
    names.emplace_back(name);
  }
  return names;
}

// A population's rows, column by column, as both storages write them.
struct Columns {
  std::size_t rows = 0;
  std::vector<std::int32_t> generation;
  std::vector<std::uint64_t> ids, parents, sources, offsets;
  std::vector<std::int8_t> operators;
  std::vector<std::uint8_t> needs, failed;
  std::vector<double> survival, novelty, descriptor, seconds, beta, delta;
  std::vector<std::string> reasons;
  std::vector<std::uint32_t> counts;
  std::vector<std::uint64_t> genome_rows;
  std::vector<std::int8_t> kinds;
  std::vector<std::uint32_t> indices;
  std::vector<std::int32_t> tag_id, tag_enh, tag_inh;

  // Calls sink(group, name, values, rows) for every column (values: a std::vector): the proteins
  // first, then the individuals, `id` last — so that a reader trusting the length of `id` finds
  // complete rows.
  template <class Sink>
  void emit(Sink&& sink) const {
    const std::size_t proteins = genome_rows.size();
    sink(kProteins, "genome_row", genome_rows, proteins);
    sink(kProteins, "kind", kinds, proteins);
    sink(kProteins, "index", indices, proteins);
    sink(kProteins, "id", tag_id, proteins);
    sink(kProteins, "enh", tag_enh, proteins);
    sink(kProteins, "inh", tag_inh, proteins);
    sink(kIndividuals, "generation", generation, rows);
    sink(kIndividuals, "parents", parents, rows);
    sink(kIndividuals, "operator", operators, rows);
    sink(kIndividuals, "needs_evaluation", needs, rows);
    sink(kIndividuals, "result_source", sources, rows);
    sink(kIndividuals, "survival", survival, rows);
    sink(kIndividuals, "novelty", novelty, rows);
    sink(kIndividuals, "descriptor", descriptor, rows);
    sink(kIndividuals, "failed", failed, rows);
    sink(kIndividuals, "failure_reason", reasons, rows);
    sink(kIndividuals, "seconds", seconds, rows);
    sink(kIndividuals, "beta", beta, rows);
    sink(kIndividuals, "delta", delta, rows);
    sink(kIndividuals, "protein_offset", offsets, rows);
    sink(kIndividuals, "protein_count", counts, rows);
    sink(kIndividuals, "id", ids, rows);
  }
};

// The columns of `population`, its first row being row `first_row` of the table and its first
// protein row `first_protein`. StoreError (from `where`), before anything is written, when an
// evaluated individual's descriptor does not have `dimension` values or an unevaluated one has an
// evaluation.
Columns columns_of(const Object& where, int generation, std::span<const Individual> population,
                   std::size_t dimension, std::uint64_t first_row, std::uint64_t first_protein) {
  for (const Individual& ind : population) {
    const std::string who = "genome " + std::to_string(value_of(ind.id));
    const bool evaluated = ind.result_source != kNoGenome;
    if (evaluated && ind.evaluation.descriptor.size() != dimension)
      where.reject("cannot store " + who + ": its descriptor has " +
                   std::to_string(ind.evaluation.descriptor.size()) + " values, the table's " +
                   std::to_string(dimension));
    if (!evaluated && !(ind.evaluation == Evaluation{}))
      where.reject("cannot store " + who + ": it has an evaluation but no result source");
    if (ind.parents.size() > 2) where.reject("cannot store " + who + ": more than two parents");
  }
  Columns c;
  c.rows = population.size();
  c.generation.assign(c.rows, generation);
  std::uint64_t protein_row = first_protein;
  for (std::size_t i = 0; i < c.rows; ++i) {
    const Individual& ind = population[i];
    c.ids.push_back(value_of(ind.id));
    for (std::size_t p = 0; p < 2; ++p)
      c.parents.push_back(p < ind.parents.size() ? value_of(ind.parents[p]) : 0);
    c.operators.push_back(static_cast<std::int8_t>(ind.made_by));
    c.needs.push_back(ind.needs_evaluation ? 1 : 0);
    c.sources.push_back(value_of(ind.result_source));
    c.survival.push_back(ind.evaluation.survival);
    c.novelty.push_back(ind.novelty);
    if (ind.result_source != kNoGenome)
      c.descriptor.insert(c.descriptor.end(), ind.evaluation.descriptor.begin(),
                          ind.evaluation.descriptor.end());
    else
      c.descriptor.insert(c.descriptor.end(), dimension, 0.0);
    c.failed.push_back(ind.evaluation.failed ? 1 : 0);
    c.reasons.push_back(ind.evaluation.failure_reason);
    c.seconds.push_back(ind.evaluation.seconds);
    c.beta.push_back(ind.genome.beta);
    c.delta.push_back(ind.genome.delta);
    c.offsets.push_back(protein_row);
    c.counts.push_back(static_cast<std::uint32_t>(ind.genome.protein_count()));
    auto add_proteins = [&](const std::vector<Protein>& list, ProteinKind kind) {
      for (std::size_t k = 0; k < list.size(); ++k) {
        c.genome_rows.push_back(first_row + i);
        c.kinds.push_back(static_cast<std::int8_t>(kind));
        c.indices.push_back(static_cast<std::uint32_t>(k));
        c.tag_id.push_back(list[k].id);
        c.tag_enh.push_back(list[k].enh);
        c.tag_inh.push_back(list[k].inh);
      }
    };
    add_proteins(ind.genome.inputs, ProteinKind::input);
    add_proteins(ind.genome.outputs, ProteinKind::output);
    add_proteins(ind.genome.regulatory, ProteinKind::regulatory);
    protein_row += ind.genome.protein_count();
  }
  return c;
}

void write_names(const Group& individuals, const Group& proteins) {
  write_attribute(individuals.open_dataset("operator"), "names", operator_names());
  write_attribute(proteins.open_dataset("kind"), "names", kKindNames);
}

}  // namespace

PopulationTable PopulationTable::create(const Group& parent, std::size_t descriptor_dimension) {
  Group individuals = parent.create_group("individuals");
  individuals.create_column<std::int32_t>("generation");
  individuals.create_column<std::uint64_t>("id");
  individuals.create_table<std::uint64_t>("parents", 2);
  individuals.create_column<std::int8_t>("operator");
  individuals.create_column<std::uint8_t>("needs_evaluation");
  individuals.create_column<std::uint64_t>("result_source");
  individuals.create_column<double>("survival");
  individuals.create_column<double>("novelty");
  individuals.create_table<double>("descriptor", descriptor_dimension);
  individuals.create_column<std::uint8_t>("failed");
  individuals.create_column<std::string>("failure_reason");
  individuals.create_column<double>("seconds");
  individuals.create_column<double>("beta");
  individuals.create_column<double>("delta");
  individuals.create_column<std::uint64_t>("protein_offset");
  individuals.create_column<std::uint32_t>("protein_count");

  Group proteins = parent.create_group("proteins");
  proteins.create_column<std::uint64_t>("genome_row");
  proteins.create_column<std::int8_t>("kind");
  proteins.create_column<std::uint32_t>("index");
  proteins.create_column<std::int32_t>("id");
  proteins.create_column<std::int32_t>("enh");
  proteins.create_column<std::int32_t>("inh");
  write_names(individuals, proteins);
  return {std::move(individuals), std::move(proteins)};
}

PopulationTable PopulationTable::open(const Group& parent) {
  return {parent.open_group("individuals"), parent.open_group("proteins")};
}

void PopulationTable::check_columns(std::size_t rows) const {
  Columns{}.emit([&](const char* group_name, const char* name, const auto&, std::size_t) {
    const bool individual = std::string_view(group_name) == kIndividuals;
    const Group& group = individual ? individuals_ : proteins_;
    if (individual)
      require_column_rows(group, name, rows, "individuals");
    else
      require_column(group, name);
  });
}

std::size_t PopulationTable::rows() const {
  return individuals_.open_dataset("id").rows();
}

std::size_t PopulationTable::protein_rows() const {
  return proteins_.open_dataset("genome_row").rows();
}

std::size_t PopulationTable::descriptor_dimension() const {
  return individuals_.open_dataset("descriptor").row_width();
}

void PopulationTable::append(int generation, std::span<const Individual> population) {
  const Columns columns = columns_of(individuals_, generation, population, descriptor_dimension(),
                                     rows(), protein_rows());
  columns.emit([&](const char* group, const char* name, const auto& values, std::size_t count) {
    (group == kProteins ? proteins_ : individuals_)
        .open_dataset(name)
        .append_rows(std::span(values), count);
  });
}

void PopulationTable::write(const Group& parent, int generation,
                            std::span<const Individual> population,
                            std::size_t descriptor_dimension) {
  const Group individuals = parent.create_group(kIndividuals);
  const Group proteins = parent.create_group(kProteins);
  const Columns columns =
      columns_of(individuals, generation, population, descriptor_dimension, 0, 0);
  columns.emit([&](const char* group, const char* name, const auto& values, std::size_t count) {
    std::vector<hsize_t> dims{count};
    if (std::string_view(name) == "parents") dims.push_back(2);
    if (std::string_view(name) == "descriptor") dims.push_back(descriptor_dimension);
    (group == kProteins ? proteins : individuals).write_array(name, values, dims);
  });
  write_names(individuals, proteins);
}

std::vector<std::int32_t> PopulationTable::generations(std::size_t first, std::size_t count) const {
  return individuals_.open_dataset("generation").read_rows<std::int32_t>(first, count);
}

std::vector<Individual> PopulationTable::read(std::size_t first, std::size_t count) const {
  auto column = [&](const char* name) { return individuals_.open_dataset(name); };
  const auto ids = column("id").read_rows<std::uint64_t>(first, count);
  const auto parents = column("parents").read_rows<std::uint64_t>(first, count);
  const auto operators = column("operator").read_rows<std::int8_t>(first, count);
  const auto needs = column("needs_evaluation").read_rows<std::uint8_t>(first, count);
  const auto sources = column("result_source").read_rows<std::uint64_t>(first, count);
  const auto survival = column("survival").read_rows<double>(first, count);
  const auto novelty = column("novelty").read_rows<double>(first, count);
  const Dataset descriptor_column = column("descriptor");
  const std::size_t dimension = descriptor_column.row_width();
  const auto descriptor = descriptor_column.read_rows<double>(first, count);
  const auto failed = column("failed").read_rows<std::uint8_t>(first, count);
  const auto reasons = column("failure_reason").read_rows<std::string>(first, count);
  const auto seconds = column("seconds").read_rows<double>(first, count);
  const auto beta = column("beta").read_rows<double>(first, count);
  const auto delta = column("delta").read_rows<double>(first, count);
  const auto offsets = column("protein_offset").read_rows<std::uint64_t>(first, count);
  const auto counts = column("protein_count").read_rows<std::uint32_t>(first, count);
  if (count == 0) return {};

  const std::uint64_t protein_first = offsets.front();
  for (std::size_t i = 0; i + 1 < count; ++i)
    if (offsets[i + 1] != offsets[i] + counts[i])
      individuals_.reject("damaged: protein_offset of row " + std::to_string(first + i + 1) +
                          " does not follow the row before it");
  const std::uint64_t protein_count = offsets.back() + counts.back() - protein_first;
  auto protein_column = [&]<class T>(const char* name, T) {
    return proteins_.open_dataset(name).read_rows<T>(protein_first, protein_count);
  };
  const auto genome_rows = protein_column("genome_row", std::uint64_t{});
  const auto kinds = protein_column("kind", std::int8_t{});
  const auto indices = protein_column("index", std::uint32_t{});
  const auto tag_id = protein_column("id", std::int32_t{});
  const auto tag_enh = protein_column("enh", std::int32_t{});
  const auto tag_inh = protein_column("inh", std::int32_t{});

  std::vector<Individual> population(count);
  for (std::size_t i = 0; i < count; ++i) {
    Individual& ind = population[i];
    ind.id = GenomeId{ids[i]};
    for (std::size_t p = 0; p < 2; ++p)
      if (parents[2 * i + p] != 0) ind.parents.push_back(GenomeId{parents[2 * i + p]});
    if (operators[i] < 0 || static_cast<std::size_t>(operators[i]) >= operator_names().size())
      individuals_.reject("damaged: operator " + std::to_string(operators[i]) + " in row " +
                          std::to_string(first + i));
    ind.made_by = static_cast<Operator>(operators[i]);
    ind.needs_evaluation = needs[i] != 0;
    ind.result_source = GenomeId{sources[i]};
    ind.evaluation.survival = survival[i];
    ind.novelty = novelty[i];
    if (ind.result_source != kNoGenome)
      ind.evaluation.descriptor.assign(
          descriptor.begin() + static_cast<std::ptrdiff_t>(i * dimension),
          descriptor.begin() + static_cast<std::ptrdiff_t>((i + 1) * dimension));
    ind.evaluation.failed = failed[i] != 0;
    ind.evaluation.failure_reason = reasons[i];
    ind.evaluation.seconds = seconds[i];
    ind.genome.beta = beta[i];
    ind.genome.delta = delta[i];
    for (std::uint64_t r = offsets[i] - protein_first; r < offsets[i] - protein_first + counts[i];
         ++r) {
      if (genome_rows[r] != first + i)
        proteins_.reject("damaged: protein row " + std::to_string(protein_first + r) +
                         " belongs to genome row " + std::to_string(genome_rows[r]) +
                         ", expected " + std::to_string(first + i));
      std::vector<Protein>* list = nullptr;
      switch (static_cast<ProteinKind>(kinds[r])) {
        case ProteinKind::input:
          list = &ind.genome.inputs;
          break;
        case ProteinKind::output:
          list = &ind.genome.outputs;
          break;
        case ProteinKind::regulatory:
          list = &ind.genome.regulatory;
          break;
        default:
          proteins_.reject("damaged: kind " + std::to_string(kinds[r]) + " in row " +
                           std::to_string(protein_first + r));
      }
      if (indices[r] != list->size())
        proteins_.reject("damaged: protein row " + std::to_string(protein_first + r) +
                         " is out of order");
      list->push_back({tag_id[r], tag_enh[r], tag_inh[r]});
    }
  }
  return population;
}

void PopulationTable::truncate(std::size_t rows) {
  const std::size_t stored = this->rows();
  if (rows > stored)
    individuals_.reject("cannot truncate " + std::to_string(stored) + " rows to " +
                        std::to_string(rows));
  std::uint64_t proteins = 0;
  if (rows > 0) {
    const auto offset =
        individuals_.open_dataset("protein_offset").read_rows<std::uint64_t>(rows - 1, 1);
    const auto count =
        individuals_.open_dataset("protein_count").read_rows<std::uint32_t>(rows - 1, 1);
    proteins = offset.front() + count.front();
  }
  // Every column, whatever a partial append left behind: a killed writer may have appended some
  // columns of a generation and not others.
  for (const std::string& name : individuals_.members())
    individuals_.open_dataset(name).resize_rows(rows);
  for (const std::string& name : proteins_.members())
    proteins_.open_dataset(name).resize_rows(proteins);
}

}  // namespace benthic::h5
