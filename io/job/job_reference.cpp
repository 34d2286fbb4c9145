#include "io/job/job_reference.hpp"

#include <stdexcept>

#include "io/job/job_file.hpp"
#include "io/job/job_param_walk.hpp"
#include "io/job/job_value.hpp"

namespace benthic {
namespace {

// Everything but the defaults, which come from each preset's walk.
KeyReference describe_key(const std::string& section, const ParamInfo& info, const auto& field) {
  using Field = std::decay_t<decltype(field)>;
  return {section,
          std::string(info.key),
          type_name(info, field),
          "",
          "",
          range_text(info, integral_param<Field>),
          std::string(info.unit),
          std::string(info.doc)};
}

std::vector<std::string> defaults(Preset preset) {
  JobParams params = job_params(preset);
  std::vector<std::string> values{toml_text(encode(params.preset))};
  for_each_param(params, [&](const std::string&, const ParamInfo&, auto& field) {
    values.push_back(toml_text(encode(field)));
  });
  return values;
}

std::string markdown_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

std::string code(const std::string& text) {
  return "`" + markdown_cell(text) + "`";
}

std::string section_title(const std::string& section) {
  return section.empty() ? "Top level" : "`[" + section + "]`";
}

}  // namespace

std::vector<KeyReference> key_reference() {
  std::vector<KeyReference> keys{describe_key("", preset_key_info, Preset::paper)};
  JobParams params;
  for_each_param(params, [&](const std::string& section, const ParamInfo& info, auto& field) {
    keys.push_back(describe_key(section, info, field));
  });
  const auto paper = defaults(Preset::paper), original = defaults(Preset::original_2016);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    keys[i].paper = paper.at(i);
    keys[i].original_2016 = original.at(i);
  }
  return keys;
}

std::string reference_markdown() {
  std::string text(reference_begin_marker);
  text += "\n";
  std::string section = "none";
  for (const auto& key : key_reference()) {
    if (key.section != section) {
      section = key.section;
      text += "\n### " + section_title(section) + "\n\n" +
              "| key | type | paper | original-2016 | range | unit | description |\n"
              "|---|---|---|---|---|---|---|\n";
    }
    // The original-2016 default in bold where the presets differ.
    const std::string original = key.original_2016 == key.paper
                                     ? code(key.original_2016)
                                     : "**" + code(key.original_2016) + "**";
    text += "| " + code(key.key) + " | " + markdown_cell(key.type) + " | " + code(key.paper) +
            " | " + original + " | " + markdown_cell(key.range) + " | " + markdown_cell(key.unit) +
            " | " + markdown_cell(key.doc) + " |\n";
  }
  return text + "\n" + std::string(reference_end_marker) + "\n";
}

std::string with_current_reference(const std::string& document) {
  const auto begin = document.find(reference_begin_marker);
  const auto end = document.find(reference_end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw std::invalid_argument("the document has no generated reference between the lines \"" +
                                std::string(reference_begin_marker) + "\" and \"" +
                                std::string(reference_end_marker) + "\"");
  auto after = end + reference_end_marker.size();
  if (after < document.size() && document[after] == '\n') ++after;
  return document.substr(0, begin) + reference_markdown() + document.substr(after);
}

std::string reference_text() {
  std::string text;
  std::string section = "none";
  for (const auto& key : key_reference()) {
    if (key.section != section) {
      section = key.section;
      text +=
          (text.empty() ? "" : "\n") + (section.empty() ? "top level" : "[" + section + "]") + "\n";
    }
    std::string kind = key.type;
    if (!key.range.empty()) kind += " in " + key.range;
    if (!key.unit.empty()) kind += " (" + key.unit + ")";
    const std::string defaults =
        key.paper == key.original_2016
            ? "default " + key.paper
            : "default " + key.paper + " (paper), " + key.original_2016 + " (original-2016)";
    text += "  " + key.key + ": " + kind + "\n      " + key.doc + "\n      " + defaults + "\n";
  }
  return text;
}

}  // namespace benthic
