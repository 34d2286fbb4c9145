// Walks a parameter struct's visitor (engine/core/param_info.hpp) as a flat list of fields:
// calls f(section, info, field) for every field, section being the dotted path of the sections
// that hold it ("evolution"; "a.b" if sections ever nest). Every job-file visitor is one lambda.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "engine/core/param_info.hpp"

namespace benthic {

template <class F>
class ParamWalker {
 public:
  ParamWalker(F& f, std::string section) : f_(f), section_(std::move(section)) {}

  template <class T>
  void operator()(const ParamInfo& info, T& field) {
    f_(std::as_const(section_), info, field);
  }

  template <class S>
  void section(std::string_view name, S& nested) {
    ParamWalker inner(f_,
                      section_.empty() ? std::string(name) : section_ + "." + std::string(name));
    nested.visit(inner);
  }

 private:
  F& f_;
  std::string section_;
};

template <class Params, class F>
void for_each_param(Params& params, F&& f) {
  ParamWalker<F> walker(f, "");
  params.visit(walker);
}

}  // namespace benthic
