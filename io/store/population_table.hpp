// A population in native HDF5 columns, one row per individual, so that plain h5py reads
// everything without Boost (DESIGN.md, "HDF5"). Run files append one generation after another
// to such a table; a checkpoint holds one population in the same layout. docs/hdf5-schema.md
// lists the columns.
//
//   individuals/  generation, id, parents (n x 2, 0 for none), operator (+ attribute `names`),
//                 needs_evaluation, result_source, survival, novelty, descriptor (n x D), failed,
//                 failure_reason, seconds, beta, delta, protein_offset, protein_count
//   proteins/     genome_row, kind (+ `names`: input, output, regulatory), index, id, enh, inh
//
// An individual not yet evaluated (result_source 0, as in a checkpoint's bred population) has a
// row of zeros as its descriptor and reads back with an empty one.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "evo/individual.hpp"
#include "io/h5/group.hpp"

namespace benthic::h5 {

class PopulationTable {
 public:
  // Empty groups `individuals` and `proteins` under `parent`, of extendible columns, for
  // descriptors of `dimension` values.
  static PopulationTable create(const Group& parent, std::size_t descriptor_dimension);
  // The groups holding `population` as generation `generation`, in fixed-size contiguous
  // datasets (a checkpoint's population, written once and covered by the checkpoint's checksum).
  static void write(const Group& parent, int generation, std::span<const Individual> population,
                    std::size_t descriptor_dimension);
  static PopulationTable open(const Group& parent);

  std::size_t rows() const;  // individuals stored
  // StoreError naming the first column of individuals/ or proteins/ that is missing, or of
  // individuals/ that holds fewer than `rows` rows (a damaged file: only a replay of that
  // generation would have found it).
  void check_columns(std::size_t rows) const;
  std::size_t protein_rows() const;
  std::size_t descriptor_dimension() const;

  // Appends `population` as rows of generation `generation`. StoreError, before anything is
  // written, when an evaluated individual's descriptor does not have descriptor_dimension()
  // values or an unevaluated one has an evaluation.
  void append(int generation, std::span<const Individual> population);
  // Rows [first, first + count) as individuals; StoreError naming the column when the rows
  // disagree with each other (a damaged or inconsistent table).
  std::vector<Individual> read(std::size_t first, std::size_t count) const;
  // The `generation` column of rows [first, first + count).
  std::vector<std::int32_t> generations(std::size_t first, std::size_t count) const;
  // Keeps the first `rows` individuals and their proteins.
  void truncate(std::size_t rows);

 private:
  PopulationTable(Group individuals, Group proteins)
      : individuals_(std::move(individuals)), proteins_(std::move(proteins)) {}

  Group individuals_;
  Group proteins_;
};

}  // namespace benthic::h5
