#include "io/store/trajectory_file.hpp"

#include <cstdio>
#include <sstream>

#include "io/h5/atomic_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/file.hpp"
#include "io/store/isolated_read.hpp"

namespace benthic {
namespace {

using h5::read_attribute;
using h5::write_attribute;

std::string frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

// One node attribute of a frame's grid in XDMF.
void xdmf_attribute(std::ostream& out, const std::string& source, const std::string& name,
                    const char* number_type, int precision, std::int32_t cells) {
  out << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "          <DataItem Dimensions=\"" << cells << "\" NumberType=\"" << number_type
      << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << source << "/" << name
      << "</DataItem>\n"
      << "        </Attribute>\n";
}

}  // namespace

std::filesystem::path xdmf_path(const std::filesystem::path& h5_path) {
  std::filesystem::path xmf = h5_path;
  xmf.replace_extension(".xmf");
  return xmf;
}

struct TrajectoryWriter::Open {
  h5::File file;
};

TrajectoryWriter::TrajectoryWriter(std::filesystem::path path, int interval,
                                   const TrajectoryInfo& info)
    : path_(std::move(path)), interval_(std::max(1, interval)) {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  h5::File file = h5::File::create(h5::temporary_path(path_));
  write_attribute(file, "schema", kTrajectorySchema);
  write_attribute(file, "schema_version", std::int32_t{kTrajectorySchemaVersion});
  write_attribute(file, "program_version", info.program_version);
  write_attribute(file, "run", info.run);
  write_attribute(file, "generation", std::int32_t{info.generation});
  write_attribute(file, "genome_id", value_of(info.genome));
  write_attribute(file, "survival", info.survival);
  write_attribute(file, "frame_interval", std::int32_t{interval_});
  file.write_scalar<std::string>("job", info.job_json);
  file.write_scalar<std::string>("genome", info.genome_json);
  file.create_group("frames");
  open_ = std::make_unique<Open>(Open{std::move(file)});
}

TrajectoryWriter::~TrajectoryWriter() {
  if (!open_) return;
  open_.reset();
  std::error_code ignored;
  std::filesystem::remove(h5::temporary_path(path_), ignored);
}

void TrajectoryWriter::record(const Frame& frame) {
  if (!open_) throw std::logic_error("TrajectoryWriter::record after finish");
  const std::size_t n = frame.id.size();
  std::vector<std::int32_t> id(n), parent(n), connectivity(n);
  std::vector<double> position(3 * n);
  std::vector<std::uint8_t> state(n);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::int32_t>(index_of(frame.id[i]));
    parent[i] =
        frame.parent[i] == kNoCell ? -1 : static_cast<std::int32_t>(index_of(frame.parent[i]));
    connectivity[i] = static_cast<std::int32_t>(i);
    for (int k = 0; k < 3; ++k)
      position[3 * i + static_cast<std::size_t>(k)] = frame.position[i][k];
    state[i] = static_cast<std::uint8_t>(frame.state[i]);
  }
  const h5::Group frames = open_->file.open_group("frames");
  const h5::Group group = frames.create_group(frame_name(steps_.size()));
  group.write_array("id", id);
  group.write_array("parent", parent);
  group.write_array("position", position, {n, 3});
  group.write_array("radius", frame.radius);
  group.write_array("light", frame.light);
  group.write_array("nutrient", frame.nutrient);
  group.write_array("state", state);
  group.write_array("connectivity", connectivity);
  write_attribute(group, "step", std::int32_t{frame.step});
  write_attribute(group, "clock", frame.clock);
  write_attribute(group, "cells", static_cast<std::int32_t>(n));
  steps_.push_back(frame.step);
  clocks_.push_back(frame.clock);
  cells_.push_back(static_cast<std::int32_t>(n));
}

void TrajectoryWriter::finish() {
  if (!open_) throw std::logic_error("TrajectoryWriter::finish twice");
  {
    h5::File& file = open_->file;
    write_attribute(file, "frames", static_cast<std::int32_t>(steps_.size()));
    const h5::Group index = file.create_group("index");
    index.write_array("step", steps_);
    index.write_array("clock", clocks_);
    index.write_array("cells", cells_);
  }
  open_->file.close();
  open_.reset();
  h5::commit_file(h5::temporary_path(path_), path_, h5::Durability::process);
  h5::write_file_atomically(xdmf_path(path_),
                            trajectory_xdmf(path_.filename().string(), steps_, clocks_, cells_),
                            h5::Durability::process);
}

std::string trajectory_xdmf(const std::string& h5_name, const std::vector<std::int32_t>& steps,
                            const std::vector<double>& clocks,
                            const std::vector<std::int32_t>& cells) {
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"organism\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t f = 0; f < steps.size(); ++f) {
    const std::int32_t n = cells[f];
    if (n == 0) continue;
    const std::string source = h5_name + ":/frames/" + frame_name(f);
    out << "      <Grid Name=\"step " << steps[f] << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << clocks[f] << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n"
        << "          <DataItem Dimensions=\"" << n
        << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << source
        << "/connectivity</DataItem>\n"
        << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          <DataItem Dimensions=\"" << n
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << source
        << "/position</DataItem>\n"
        << "        </Geometry>\n";
    xdmf_attribute(out, source, "id", "Int", 4, n);
    xdmf_attribute(out, source, "parent", "Int", 4, n);
    xdmf_attribute(out, source, "radius", "Float", 8, n);
    xdmf_attribute(out, source, "light", "Float", 8, n);
    xdmf_attribute(out, source, "nutrient", "Float", 8, n);
    xdmf_attribute(out, source, "state", "UChar", 1, n);
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

static Trajectory read_trajectory_here(const std::filesystem::path& path) {
  const h5::File file = h5::open_schema(path, kTrajectorySchema, kTrajectorySchemaVersion);
  Trajectory t;
  t.info.program_version = read_attribute<std::string>(file, "program_version");
  t.info.run = read_attribute<std::string>(file, "run");
  t.info.generation = read_attribute<std::int32_t>(file, "generation");
  t.info.genome = GenomeId{read_attribute<std::uint64_t>(file, "genome_id")};
  t.info.survival = read_attribute<double>(file, "survival");
  t.info.job_json = file.read_scalar<std::string>("job");
  t.info.genome_json = file.read_scalar<std::string>("genome");
  t.interval = read_attribute<std::int32_t>(file, "frame_interval");
  const auto frame_count = read_attribute<std::int32_t>(file, "frames");
  const h5::Group frames = file.open_group("frames");
  for (std::int32_t f = 0; f < frame_count; ++f) {
    const h5::Group group = frames.open_group(frame_name(static_cast<std::size_t>(f)));
    TrajectoryFrame frame;
    frame.step = read_attribute<std::int32_t>(group, "step");
    frame.clock = read_attribute<double>(group, "clock");
    frame.id = group.read_array<std::int32_t>("id");
    frame.parent = group.read_array<std::int32_t>("parent");
    frame.position = group.read_array<double>("position");
    frame.radius = group.read_array<double>("radius");
    frame.light = group.read_array<double>("light");
    frame.nutrient = group.read_array<double>("nutrient");
    frame.state = group.read_array<std::uint8_t>("state");
    const std::size_t n = frame.id.size();
    if (frame.parent.size() != n || frame.position.size() != 3 * n || frame.radius.size() != n ||
        frame.light.size() != n || frame.nutrient.size() != n || frame.state.size() != n)
      group.reject("damaged: the frame's datasets have different lengths");
    t.frames.push_back(std::move(frame));
  }
  return t;
}

// The file read in a child process, which sends back what it read (io/store/isolated_read.hpp):
// a file that crashes the HDF5 library is a StoreError here.
Trajectory read_trajectory(const std::filesystem::path& path) {
  return read_isolated<Trajectory>(path, [&] { return read_trajectory_here(path); });
}

void replace_trajectory_job(const std::filesystem::path& path, const std::string& job_json) {
  h5::File file =
      h5::open_schema(path, kTrajectorySchema, kTrajectorySchemaVersion, h5::Access::read_write);
  {
    const h5::Dataset job = file.open_dataset("job");
    if (job.read_scalar<std::string>() != job_json) job.write_scalar(job_json);
  }
  file.close();
}

}  // namespace benthic
