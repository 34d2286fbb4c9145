// The genome of an organism: the proteins of its artificial GRN and the two dynamics
// coefficients (SPEC.md §5.3, §6). Every cell of an organism shares it.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace benthic {

// A protein's three integer tags, each in [0, precision] (precision 32).
struct Protein {
  int id = 0;
  int enh = 0;
  int inh = 0;
  friend bool operator==(const Protein&, const Protein&) = default;
};

// Input proteins in their fixed order (SPEC §5.3); `bias` exists only when grn.bias_input.
enum class Input : int { c0, c1, c2, n, l, cn, cl, t, p, bias };
inline constexpr int kMaxInputs = 10;
// Names as the 2016 program's files spell them (SPEC §10), in the order of `Input`.
inline constexpr std::array<std::string_view, kMaxInputs> kInputNames{
    "c0", "c1", "c2", "n0", "n1", "cn0", "cn1", "t", "p", "bias"};

// Output proteins in their fixed order (SPEC §5.3).
enum class Output : int { o0, o1, o2, oN, d0, d1, d2, dn, a, q, s, sT, pd };
inline constexpr int kOutputs = 13;
inline constexpr std::array<std::string_view, kOutputs> kOutputNames{
    "o0", "o1", "o2", "on", "d0", "d1", "d2", "dn", "a", "q", "s", "st", "pd"};

struct Genome {
  std::vector<Protein> inputs;      // 9 (paper) or 10 (original-2016, with the bias)
  std::vector<Protein> outputs;     // always kOutputs
  std::vector<Protein> regulatory;  // any number, capped by the evolution at 50
  double beta = 1.0;                // dynamics coefficient, in [0.5, 2]
  double delta = 1.0;               // dynamics coefficient, in [0.5, 2]

  std::size_t protein_count() const { return inputs.size() + outputs.size() + regulatory.size(); }
  friend bool operator==(const Genome&, const Genome&) = default;
};

// A 64-bit hash of everything that defines the genome's behaviour (tags in order, beta, delta
// by their bit patterns). It keys the evaluation's random streams (SPEC §8).
std::uint64_t genome_hash(const Genome& g);

}  // namespace benthic
