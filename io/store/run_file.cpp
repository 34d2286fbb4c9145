#include "io/store/run_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/h5/atomic_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/checksum.hpp"
#include "io/job/job_errors.hpp"
#include "io/job/job_file.hpp"
#include "io/store/archive_table.hpp"
#include "io/store/descriptor_names.hpp"
#include "io/store/isolated_read.hpp"
#include "io/store/population_table.hpp"
#include "io/store/run_identity.hpp"

namespace benthic {
namespace {

using h5::read_attribute;
using h5::write_attribute;

// The statistics table's columns, each with the field of a row it stores. "generation" is
// written last, so that its length counts the complete rows.
template <class T>
struct StatisticsColumn {
  const char* name;
  T& (*field)(StatisticsRow&);
};
static_assert(std::is_same_v<std::size_t, std::uint64_t>, "counts are stored as uint64");
const StatisticsColumn<double> kValueColumns[] = {
    {"best", [](StatisticsRow& r) -> double& { return r.stats.best; }},
    {"q1", [](StatisticsRow& r) -> double& { return r.stats.q1; }},
    {"median", [](StatisticsRow& r) -> double& { return r.stats.median; }},
    {"q3", [](StatisticsRow& r) -> double& { return r.stats.q3; }},
    {"mean", [](StatisticsRow& r) -> double& { return r.stats.mean; }},
    {"evaluation_seconds", [](StatisticsRow& r) -> double& { return r.stats.evaluation_seconds; }},
    {"wall_seconds", [](StatisticsRow& r) -> double& { return r.wall_seconds; }},
};
const StatisticsColumn<std::uint64_t> kCountColumns[] = {
    {"archive_size", [](StatisticsRow& r) -> std::uint64_t& { return r.stats.archive_size; }},
    {"archive_added", [](StatisticsRow& r) -> std::uint64_t& { return r.stats.archive_added; }},
    {"evaluated", [](StatisticsRow& r) -> std::uint64_t& { return r.stats.evaluated; }},
    {"reused", [](StatisticsRow& r) -> std::uint64_t& { return r.stats.reused; }},
    {"failed", [](StatisticsRow& r) -> std::uint64_t& { return r.stats.failed; }},
    {"first_row", [](StatisticsRow& r) -> std::uint64_t& { return r.first_row; }},
    {"rows", [](StatisticsRow& r) -> std::uint64_t& { return r.rows; }},
};

void create_statistics(const h5::Group& parent) {
  const h5::Group group = parent.create_group("statistics");
  for (const auto& column : kValueColumns) group.create_column<double>(column.name);
  for (const auto& column : kCountColumns) group.create_column<std::uint64_t>(column.name);
  group.create_column<std::int32_t>("generation");
}

void append_statistics(const h5::Group& group, StatisticsRow row) {
  for (const auto& column : kValueColumns)
    group.open_dataset(column.name).append(std::span<const double>(&column.field(row), 1));
  for (const auto& column : kCountColumns)
    group.open_dataset(column.name).append(std::span<const std::uint64_t>(&column.field(row), 1));
  const std::int32_t generation = row.stats.generation;
  group.open_dataset("generation").append(std::span<const std::int32_t>(&generation, 1));
}

std::vector<StatisticsRow> read_statistics(const h5::Group& group, std::size_t count) {
  std::vector<StatisticsRow> rows(count);
  const auto generation = group.open_dataset("generation").read_rows<std::int32_t>(0, count);
  for (std::size_t i = 0; i < count; ++i) {
    rows[i].stats.generation = generation[i];
    if (generation[i] != static_cast<int>(i))
      group.reject("damaged: row " + std::to_string(i) + " is of generation " +
                   std::to_string(generation[i]));
  }
  for (const auto& column : kValueColumns) {
    const auto values = group.open_dataset(column.name).read_rows<double>(0, count);
    for (std::size_t i = 0; i < count; ++i) column.field(rows[i]) = values[i];
  }
  for (const auto& column : kCountColumns) {
    const auto values = group.open_dataset(column.name).read_rows<std::uint64_t>(0, count);
    for (std::size_t i = 0; i < count; ++i) column.field(rows[i]) = values[i];
  }
  return rows;
}

}  // namespace

RunFile RunFile::create(const std::filesystem::path& path, const RunFileHeader& header) {
  h5::File file = h5::File::create(path);
  write_attribute(file, "schema", kRunSchema);
  write_attribute(file, "schema_version", std::int32_t{kRunSchemaVersion});
  write_attribute(file, "experiment", header.experiment);
  write_run_identity(file, {header.spec, header.descriptor_dimension});
  write_attribute(file, "generations_done", std::int32_t{0});
  h5::write_provenance(file, header.provenance);
  file.write_scalar<std::string>("job", header.job_json);
  h5::PopulationTable::create(file, header.descriptor_dimension);
  h5::ArchiveTable::create(file, header.descriptor_dimension);
  // The descriptor's column names (io/store/descriptor_names.hpp), for readers and `benthic
  // export`; left out above kMaxNamedColumns (an attribute's 64 KiB limit; Nm2 of 20x20 images is
  // 2000).
  constexpr std::size_t kMaxNamedColumns = 2048;
  if (header.descriptor_dimension <= kMaxNamedColumns) {
    const std::vector<std::string> names =
        descriptor_names(header.spec.condition, header.descriptor_dimension);
    for (const char* dataset : {"individuals/descriptor", "archive/descriptor"})
      write_attribute(file.open_dataset(dataset), "names", names);
  }
  create_statistics(file);
  file.flush();
  return RunFile(std::move(file));
}

namespace {

std::string describe_run(const RunSpec& spec) {
  return spec.name() + " (run " + std::to_string(spec.index) + ", condition " + spec.condition +
         ", seed " + std::to_string(spec.seed) + ")";
}

// The job as this version reads it, without evolution.generations; null when it cannot be
// read. Read, not compared as text: a key added since the file was written takes its default,
// which keeps the behaviour of the version that wrote it, so a newer benthic still knows an
// older experiment's runs as its own.
// `why` (if given) gets the reader's first issue.
nlohmann::json comparable_job(const std::string& job_json, std::string* why = nullptr) {
  try {
    nlohmann::json job = nlohmann::json::parse(job_to_json(job_from_json(job_json)));
    job["evolution"].erase("generations");
    return job;
  } catch (const JobFileError& e) {
    if (why) *why = e.issues().empty() ? e.what() : e.issues().front().message();
    return nullptr;
  }
}

}  // namespace

std::string run_identity_mismatch(const RunFileHeader& header, const RunSpec& expected,
                                  const std::string& experiment, const std::string& job_json) {
  const RunSpec& found = header.spec;
  if (found.index != expected.index || found.condition != expected.condition ||
      found.seed != expected.seed || header.experiment != experiment)
    return "belongs to run " + describe_run(found) + " of experiment '" + header.experiment +
           "', not to " + describe_run(expected) + " of experiment '" + experiment +
           "' as experiment.h5 lists it";
  std::string unreadable;
  const nlohmann::json stored = comparable_job(header.job_json, &unreadable);
  if (stored.is_null() && !unreadable.empty())
    return "holds a job this version of benthic cannot read (" + unreadable +
           "); it was written by benthic " + header.provenance.program_version;
  if (stored.is_null() || stored != comparable_job(job_json))
    return "was made with another job than experiment.h5's (beyond evolution.generations)";
  return "";
}

RunFile RunFile::open(const std::filesystem::path& path, h5::Access access) {
  if (access == h5::Access::read_write) return open_here(path, access);
  // A file given to a reader is read whole in a child process first: the header, the archive
  // and every object's content.
  const int done = read_isolated<int>(path, [&] {
    const RunFile run = open_here(path, access);
    run.header();
    run.archive();
    h5::content_checksum(*run.file_);
    return run.generations_done();
  });
  return RunFile(path, done);
}

template <class T>
T RunFile::read(const std::function<T(const RunFile&)>& here) const {
  if (file_) return here(*this);
  return read_isolated<T>(path_, [&] { return here(open_here(path_, h5::Access::read_only)); });
}

h5::File& RunFile::writable() {
  if (!file_) throw StoreError(path_, "", "cannot be changed: it was opened for reading");
  return *file_;
}

RunFile RunFile::open_here(const std::filesystem::path& path, h5::Access access) {
  RunFile run(h5::open_schema(path, kRunSchema, kRunSchemaVersion, access));
  // A run file whose attribute claims more generations than its tables hold is damaged.
  const int done = run.generations_done();
  if (done < 0) throw StoreError(path, "", "damaged: generations_done is negative");
  const std::vector<StatisticsRow> rows = run.statistics(static_cast<std::size_t>(done));
  // Every table holds the rows its statistics count: a missing dataset is found here, by every
  // reader, before anything is changed (only replay used to notice).
  const StatisticsRow* last = rows.empty() ? nullptr : &rows.back();
  h5::PopulationTable::open(*run.file_).check_columns(last ? last->first_row + last->rows : 0);
  h5::ArchiveTable::open(*run.file_).check_columns(last ? last->stats.archive_size : 0);
  return run;
}

RunFileHeader RunFile::header() const {
  return read<RunFileHeader>([](const RunFile& run) {
    const h5::File& file = *run.file_;
    RunFileHeader header;
    const RunIdentity identity = read_run_identity(file);
    header.spec = identity.spec;
    header.descriptor_dimension = identity.descriptor_dimension;
    header.experiment = read_attribute<std::string>(file, "experiment");
    header.job_json = file.read_scalar<std::string>("job");
    header.provenance = h5::read_provenance(file);
    return header;
  });
}

int RunFile::generations_done() const {
  if (!file_) return generations_done_;
  return read_attribute<std::int32_t>(*file_, "generations_done");
}

void RunFile::append_generation(std::span<const Individual> population,
                                const GenerationStats& stats, double wall_seconds,
                                const NoveltyArchive& archive) {
  h5::File& file = writable();
  const int done = generations_done();
  if (stats.generation != done)
    file.reject("cannot append generation " + std::to_string(stats.generation) + " after " +
                std::to_string(done) + " generations");
  // Leftovers of an interrupted append go first, so that the new rows land where they belong.
  truncate(done);
  h5::PopulationTable population_table = h5::PopulationTable::open(file);
  const std::uint64_t first_row = population_table.rows();
  population_table.append(stats.generation, population);
  h5::ArchiveTable::open(file).append_new(archive);
  append_statistics(file.open_group("statistics"), {stats, wall_seconds, first_row,
                                                    static_cast<std::uint64_t>(population.size())});
  file.flush();
  write_attribute(file, "generations_done", std::int32_t{done + 1});
  file.flush();
}

std::vector<StatisticsRow> RunFile::statistics(std::size_t count) const {
  return read_statistics(file_->open_group("statistics"), count);
}

std::vector<StatisticsRow> RunFile::statistics() const {
  return read<std::vector<StatisticsRow>>([](const RunFile& run) {
    return run.statistics(static_cast<std::size_t>(run.generations_done()));
  });
}

std::vector<Individual> RunFile::generation_here(int generation) const {
  const h5::File& file = *file_;
  const int done = generations_done();
  if (generation < 0 || generation >= done)
    file.reject("has no generation " + std::to_string(generation) + " (" + std::to_string(done) +
                " done)");
  const StatisticsRow row = statistics(static_cast<std::size_t>(generation) + 1).back();
  const h5::PopulationTable table = h5::PopulationTable::open(file);
  std::vector<Individual> population = table.read(row.first_row, row.rows);
  for (std::int32_t g : table.generations(row.first_row, row.rows))
    if (g != generation)
      file.reject("damaged: the rows of generation " + std::to_string(generation) +
                  " hold generation " + std::to_string(g));
  return population;
}

std::vector<Individual> RunFile::generation(int generation) const {
  return read<std::vector<Individual>>(
      [generation](const RunFile& run) { return run.generation_here(generation); });
}

std::vector<std::vector<Individual>> RunFile::generations(int first, int count) const {
  return read<std::vector<std::vector<Individual>>>([first, count](const RunFile& run) {
    std::vector<std::vector<Individual>> populations;
    for (int g = first; g < first + count; ++g) populations.push_back(run.generation_here(g));
    return populations;
  });
}

void RunFile::for_each_generation(
    const std::function<void(int, const std::vector<Individual>&)>& visit,
    std::uint64_t rows_per_read) const {
  const std::vector<StatisticsRow> rows = statistics();
  const int done = static_cast<int>(rows.size());
  for (int first = 0; first < done;) {
    // As many generations as fit in rows_per_read individuals, one at least.
    int count = 1;
    std::uint64_t block_rows = rows[static_cast<std::size_t>(first)].rows;
    while (first + count < done &&
           block_rows + rows[static_cast<std::size_t>(first + count)].rows <= rows_per_read)
      block_rows += rows[static_cast<std::size_t>(first + count++)].rows;
    const std::vector<std::vector<Individual>> block = generations(first, count);
    for (int i = 0; i < count; ++i) visit(first + i, block[static_cast<std::size_t>(i)]);
    first += count;
  }
}

NoveltyArchive RunFile::archive() const {
  return read<NoveltyArchive>([](const RunFile& run) {
    const std::vector<StatisticsRow> rows =
        run.statistics(static_cast<std::size_t>(run.generations_done()));
    return h5::ArchiveTable::open(*run.file_)
        .read(rows.empty() ? 0 : rows.back().stats.archive_size);
  });
}

void RunFile::replace_job(const std::string& job_json) {
  h5::File& file = writable();
  file.open_dataset("job").write_scalar(job_json);
  file.flush();
}

void RunFile::truncate(int generations) {
  h5::File& file = writable();
  const int done = generations_done();
  if (generations < 0 || generations > done)
    file.reject("cannot keep " + std::to_string(generations) + " generations of " +
                std::to_string(done));
  const std::vector<StatisticsRow> rows = statistics(static_cast<std::size_t>(generations));
  const std::size_t individuals = rows.empty() ? 0 : rows.back().first_row + rows.back().rows;
  const std::size_t archive = rows.empty() ? 0 : rows.back().stats.archive_size;
  h5::PopulationTable::open(file).truncate(individuals);
  h5::ArchiveTable::open(file).truncate(archive);
  const h5::Group statistics_group = file.open_group("statistics");
  for (const std::string& name : statistics_group.members())
    statistics_group.open_dataset(name).resize_rows(static_cast<std::size_t>(generations));
  write_attribute(file, "generations_done", std::int32_t{generations});
  file.flush();
}

namespace {

std::filesystem::path marker_of(const std::filesystem::path& copy) {
  std::filesystem::path marker = copy;
  marker += ".writing";
  return marker;
}

// Reads every dataset and attribute of `copy`: the check that a copy is whole (every chunk's
// checksum, every object header's).
void verify(const std::filesystem::path& copy) {
  RunFile::open(copy, h5::Access::read_only);  // its reading child checks every object
}

bool usable(const std::filesystem::path& copy, std::string& problem) {
  if (std::filesystem::exists(marker_of(copy))) {
    problem = copy.string() + " was being written when the job was killed";
    return false;
  }
  try {
    verify(copy);
    return true;
  } catch (const StoreError& e) {
    problem = e.what();
    return false;
  }
}

// Replaces `to` by a copy of `from`, atomically.
void copy_over(const std::filesystem::path& from, const std::filesystem::path& to) {
  const std::filesystem::path temporary = h5::temporary_path(to);
  std::filesystem::copy_file(from, temporary, std::filesystem::copy_options::overwrite_existing);
  h5::commit_file(temporary, to, h5::Durability::process);
  std::filesystem::remove(marker_of(to));
}

}  // namespace

std::filesystem::path MirroredRunFile::mirror() const {
  std::filesystem::path mirror = path_;
  mirror += ".mirror";
  return mirror;
}

std::filesystem::path MirroredRunFile::readable_copy() const {
  const bool run_file_changing = std::filesystem::exists(marker_of(path_));
  const bool mirror_whole =
      std::filesystem::exists(mirror()) && !std::filesystem::exists(marker_of(mirror()));
  return run_file_changing && mirror_whole ? mirror() : path_;
}

void MirroredRunFile::create(const RunFileHeader& header) const {
  std::filesystem::remove(marker_of(path_));
  std::filesystem::remove(marker_of(mirror()));
  RunFile::create(path_, header).close();
  copy_over(path_, mirror());
}

std::string MirroredRunFile::recover() const {
  std::string primary_problem, mirror_problem;
  const bool primary_ok = usable(path_, primary_problem);
  const bool mirror_exists = std::filesystem::exists(mirror());
  const bool mirror_ok = mirror_exists && usable(mirror(), mirror_problem);
  if (primary_ok && mirror_ok) return "";
  if (primary_ok) {
    copy_over(path_, mirror());
    return mirror_exists ? "mirror restored from " + path_.string() + " (" + mirror_problem + ")"
                         : "";
  }
  if (mirror_ok) {
    copy_over(mirror(), path_);
    return path_.string() + " restored from its mirror (" + primary_problem + ")";
  }
  throw StoreError(path_, "",
                   "neither the run file nor its mirror is usable: " + primary_problem +
                       (mirror_exists ? "; " + mirror_problem : "; no mirror"));
}

void MirroredRunFile::change_both(const std::function<void(RunFile&)>& change) const {
  if (!std::filesystem::exists(mirror())) copy_over(path_, mirror());
  for (const std::filesystem::path& copy : {path_, mirror()}) {
    const std::filesystem::path marker = marker_of(copy);
    std::ofstream(marker).close();
    RunFile file = RunFile::open(copy, h5::Access::read_write);
    change(file);
    file.close();
    std::filesystem::remove(marker);
  }
}

void MirroredRunFile::append_generation(std::span<const Individual> population,
                                        const GenerationStats& stats, double wall_seconds,
                                        const NoveltyArchive& archive) const {
  change_both(
      [&](RunFile& file) { file.append_generation(population, stats, wall_seconds, archive); });
}

void MirroredRunFile::truncate(int generations) const {
  // An unmarked copy holds exactly its generations_done (rows are counted only once written), so
  // copies already at `generations` need nothing.
  auto at = [&](const std::filesystem::path& copy) {
    return RunFile::open(copy, h5::Access::read_only).generations_done() == generations;
  };
  if (at(path_) && (!std::filesystem::exists(mirror()) || at(mirror()))) return;
  change_both([&](RunFile& file) { file.truncate(generations); });
}

void MirroredRunFile::replace_job(const std::string& job_json) const {
  if (RunFile::open(path_, h5::Access::read_only).header().job_json == job_json) return;
  change_both([&](RunFile& file) { file.replace_job(job_json); });
}

int MirroredRunFile::generations_done() const {
  // A kill between the two appends of a generation leaves the mirror one generation behind.
  int done = RunFile::open(path_, h5::Access::read_only).generations_done();
  if (std::filesystem::exists(mirror()))
    done = std::min(done, RunFile::open(mirror(), h5::Access::read_only).generations_done());
  return done;
}

void MirroredRunFile::finish() const {
  std::filesystem::remove(mirror());
}

}  // namespace benthic
