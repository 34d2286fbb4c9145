#include "io/store/experiment_file.hpp"

#include "io/h5/atomic_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/file.hpp"
#include "io/store/isolated_read.hpp"

namespace benthic {
namespace {

using h5::read_attribute;
using h5::write_attribute;

}  // namespace

void write_experiment_file(const std::filesystem::path& path, const ExperimentRecord& record) {
  const std::filesystem::path temporary = h5::temporary_path(path);
  {
    h5::File file = h5::File::create(temporary);
    write_attribute(file, "schema", kExperimentSchema);
    write_attribute(file, "schema_version", std::int32_t{kExperimentSchemaVersion});
    write_attribute(file, "experiment", record.name);
    write_attribute(file, "generations", std::int32_t{record.generations});
    h5::write_provenance(file, record.provenance);
    file.write_scalar<std::string>("job", record.job_json);
    std::vector<std::uint64_t> index, seed;
    std::vector<std::string> condition, name, status;
    std::vector<std::int32_t> done;
    for (const RunEntry& run : record.runs) {
      index.push_back(run.spec.index);
      condition.push_back(run.spec.condition);
      seed.push_back(run.spec.seed);
      name.push_back(run.file);
      status.emplace_back(enum_name(run.status));
      done.push_back(run.generations_done);
    }
    {
      const h5::Group runs = file.create_group("runs");
      runs.write_array("index", index);
      runs.write_array("condition", condition);
      runs.write_array("seed", seed);
      runs.write_array("file", name);
      runs.write_array("status", status);
      runs.write_array("generations_done", done);
    }  // closed before the file
    file.close();
  }
  h5::commit_file(temporary, path, h5::Durability::disk);
}

static ExperimentRecord read_experiment_file_here(const std::filesystem::path& path) {
  const h5::File file = h5::open_schema(path, kExperimentSchema, kExperimentSchemaVersion);
  ExperimentRecord record;
  record.name = read_attribute<std::string>(file, "experiment");
  record.generations = read_attribute<std::int32_t>(file, "generations");
  record.provenance = h5::read_provenance(file);
  record.job_json = file.read_scalar<std::string>("job");
  const h5::Group runs = file.open_group("runs");
  const auto index = runs.read_array<std::uint64_t>("index");
  const auto condition = runs.read_array<std::string>("condition");
  const auto seed = runs.read_array<std::uint64_t>("seed");
  const auto name = runs.read_array<std::string>("file");
  const auto status = runs.read_array<std::string>("status");
  const auto done = runs.read_array<std::int32_t>("generations_done");
  const std::size_t n = index.size();
  if (condition.size() != n || seed.size() != n || name.size() != n || status.size() != n ||
      done.size() != n)
    runs.reject("damaged: the columns of the runs table have different lengths");
  for (std::size_t i = 0; i < n; ++i) {
    const auto run_status = enum_from_name<RunStatus>(status[i]);
    if (!run_status) runs.reject("damaged: unknown status '" + status[i] + "'");
    record.runs.push_back({{index[i], condition[i], seed[i]}, name[i], *run_status, done[i]});
  }
  return record;
}

// The file read in a child process, which sends back what it read (io/store/isolated_read.hpp):
// a file that crashes the HDF5 library is a StoreError here.
ExperimentRecord read_experiment_file(const std::filesystem::path& path) {
  return read_isolated<ExperimentRecord>(path, [&] { return read_experiment_file_here(path); });
}

}  // namespace benthic
