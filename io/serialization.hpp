// The Boost.Serialization of the model's types that cross processes, found by argument-dependent
// lookup: the farm's messages (io/messages.hpp) and what a child reading a stored file sends back
// (io/store/stored_serialization.hpp). One serialize() per type, here: two in two files would
// break the one-definition rule.
//
// A field added to one of these types must be added to its serialize(): the round-trip tests of
// tests/io/serialization_test.cpp compare whole values, with every field set.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "engine/grn/genome.hpp"
#include "evo/generation_stats.hpp"
#include "evo/individual.hpp"
#include "evo/novelty.hpp"
#include "evo/run.hpp"

namespace benthic {

// `ar & a & b ...`, written as a fold (which clang-format leaves readable).
template <class Archive, class... Fields>
void serialize_fields(Archive& ar, Fields&... fields) {
  (ar & ... & fields);
}

// Indices, strong ids and enums travel as fixed-width integers (Boost would narrow an enum to
// int); a saved object is only read, the copy is written back when loading.
template <class Archive, class T, class Wire>
void serialize_as(Archive& ar, T& value) {
  Wire wire = static_cast<Wire>(value);
  serialize_fields(ar, wire);
  if constexpr (Archive::is_loading::value) value = static_cast<T>(wire);
}

// Genome ids, one by one as 64-bit integers.
template <class Archive>
void serialize_ids(Archive& ar, std::vector<GenomeId>& ids) {
  std::uint64_t count = ids.size();
  serialize_fields(ar, count);
  if constexpr (Archive::is_loading::value) ids.resize(count);
  for (GenomeId& id : ids) serialize_as<Archive, GenomeId, std::uint64_t>(ar, id);
}

template <class Archive>
void serialize(Archive& ar, Protein& p, unsigned) {
  serialize_fields(ar, p.id, p.enh, p.inh);
}

template <class Archive>
void serialize(Archive& ar, Genome& g, unsigned) {
  serialize_fields(ar, g.inputs, g.outputs, g.regulatory, g.beta, g.delta);
}

template <class Archive>
void serialize(Archive& ar, Evaluation& e, unsigned) {
  serialize_fields(ar, e.survival, e.descriptor, e.failed, e.failure_reason, e.seconds);
}

template <class Archive>
void serialize(Archive& ar, Individual& i, unsigned) {
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, i.id);
  serialize_fields(ar, i.genome);
  serialize_ids(ar, i.parents);
  serialize_as<Archive, Operator, std::int32_t>(ar, i.made_by);
  serialize_fields(ar, i.needs_evaluation);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, i.result_source);
  serialize_fields(ar, i.evaluation, i.novelty);
}

// The archive as its entries, restored through NoveltyArchive::add (as a checkpoint is).
template <class Archive>
void serialize(Archive& ar, NoveltyArchive& archive, unsigned) {
  std::uint64_t size = archive.size();
  std::uint64_t dimension = archive.dimension();
  serialize_fields(ar, size, dimension);
  if constexpr (Archive::is_loading::value) {
    archive = NoveltyArchive();
    std::vector<double> descriptor(dimension);
    for (std::uint64_t i = 0; i < size; ++i) {
      GenomeId genome = kNoGenome;
      int generation = 0;
      serialize_fields(ar, descriptor);
      serialize_as<Archive, GenomeId, std::uint64_t>(ar, genome);
      serialize_as<Archive, int, std::int32_t>(ar, generation);
      archive.add(descriptor, genome, generation);
    }
  } else {
    for (std::size_t i = 0; i < archive.size(); ++i) {
      const ArchiveEntry entry = archive.entry(i);
      std::vector<double> descriptor(entry.descriptor.begin(), entry.descriptor.end());
      GenomeId genome = entry.genome;
      int generation = entry.generation;
      serialize_fields(ar, descriptor);
      serialize_as<Archive, GenomeId, std::uint64_t>(ar, genome);
      serialize_as<Archive, int, std::int32_t>(ar, generation);
    }
  }
}

template <class Archive>
void serialize(Archive& ar, RunSpec& s, unsigned) {
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.index);
  serialize_fields(ar, s.condition, s.seed);
}

template <class Archive>
void serialize(Archive& ar, RunState& s, unsigned) {
  serialize_as<Archive, int, std::int32_t>(ar, s.generation);
  serialize_fields(ar, s.population, s.archive);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, s.next_id);
}

template <class Archive>
void serialize(Archive& ar, GenerationStats& s, unsigned) {
  serialize_as<Archive, int, std::int32_t>(ar, s.generation);
  serialize_fields(ar, s.best, s.q1, s.median, s.q3, s.mean);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.archive_size);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.archive_added);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.evaluated);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.reused);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, s.failed);
  serialize_fields(ar, s.evaluation_seconds);
}

}  // namespace benthic
