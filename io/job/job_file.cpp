// Reading a job: TOML text (or job_to_json's JSON) and the --set overrides, in layers by origin,
// every name checked, resolved over the preset's defaults and validated. The writing is
// job_writing.cpp.
#include "io/job/job_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <toml.hpp>

#include "io/job/job_param_walk.hpp"
#include "io/job/job_value.hpp"
#include "io/job/key_suggest.hpp"
#include "io/job/toml_guard.hpp"

namespace benthic {
namespace {

constexpr std::string_view command_line_source = "command line";

// The sections and keys the visitor knows, in its order.
struct KnownKeys {
  std::vector<std::string> sections;
  std::vector<std::string> keys;  // "section.key"

  bool has_section(const std::string& name) const {
    return std::find(sections.begin(), sections.end(), name) != sections.end();
  }
  bool has_key(const std::string& name) const {
    return std::find(keys.begin(), keys.end(), name) != keys.end();
  }
  // A table on the way to a known section, e.g. "a" of "a.b".
  bool encloses_section(const std::string& name) const {
    return std::any_of(sections.begin(), sections.end(),
                       [&](const std::string& s) { return s.rfind(name + ".", 0) == 0; });
  }
};

const KnownKeys& known_keys() {
  static const KnownKeys known = [] {
    KnownKeys k;
    JobParams params;
    for_each_param(params, [&](const std::string& section, const ParamInfo& info, auto&) {
      if (!k.has_section(section)) k.sections.push_back(section);
      k.keys.push_back(section + "." + std::string(info.key));
    });
    return k;
  }();
  return known;
}

std::string join(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

// "evolution.population" -> {"evolution", "population"}; "population" -> {"", "population"}.
std::pair<std::string, std::string> split_key(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return {"", path};
  return {path.substr(0, dot), path.substr(dot + 1)};
}

std::string section_suggestion(const std::string& name) {
  const auto& known = known_keys();
  if (auto best = closest_name(name, known.sections)) return "; did you mean [" + *best + "]?";
  return "; valid sections: " + join(known.sections);
}

// The closest key by its own name, anywhere (a key put in the wrong section is found), a key of
// the same section winning a tie.
std::string key_suggestion(const std::string& section, const std::string& key) {
  const auto& known = known_keys();
  std::optional<std::string> best;
  std::size_t best_score = 0, best_distance = 0;
  for (const auto& candidate : known.keys) {
    const auto [candidate_section, candidate_key] = split_key(candidate);
    const std::size_t distance = edit_distance(key, candidate_key);
    const std::size_t score = 2 * distance + (candidate_section == section ? 0 : 1);
    if (!best || score < best_score) {
      best = candidate;
      best_score = score;
      best_distance = distance;
    }
  }
  if (best && plausible_typo(key, best_distance)) return "; did you mean `" + *best + "`?";
  if (!known.has_section(section)) return "";
  std::vector<std::string> keys_of_section;
  for (const auto& candidate : known.keys)
    if (split_key(candidate).first == section)
      keys_of_section.push_back(split_key(candidate).second);
  return "; valid keys in [" + section + "]: " + join(keys_of_section);
}

struct Place {
  std::string source;
  int line = 0;
};

struct LayerEntry {
  toml::value value;
  std::optional<std::string> bare_text;  // --set's text, for fields that take it unquoted
  Place place;
};

// The values one origin (the file, or the command line) gives, by dotted key, and the problems
// found in them.
struct Layer {
  Origin origin;
  std::map<std::string, LayerEntry> entries;
  std::map<std::string, Place> tables;  // tables that are not keys, by dotted name
  std::vector<JobIssue> issues;
};

void flatten(const toml::value& table, const std::string& prefix, const std::string& source,
             bool has_lines, Layer& layer) {
  for (const auto& [key, value] : table.as_table()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const Place place{source, has_lines ? static_cast<int>(value.location().line()) : 0};
    if (value.is_table() && path != "preset" && !known_keys().has_key(path)) {
      layer.tables[path] = place;
      flatten(value, path, source, has_lines, layer);
    } else {
      layer.entries[path] = LayerEntry{value, std::nullopt, place};
    }
  }
}

Layer file_layer(const toml::value* document, const std::string& source, bool has_lines) {
  Layer layer{Origin::file, {}, {}, {}};
  if (document) flatten(*document, "", source, has_lines, layer);
  return layer;
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

// A --set value is TOML; failing that, a bare word, or a list of bare words like [survival, nm0]
// (a shell removes the quotes of ["survival"] unless the whole argument is quoted).
toml::value parse_override_value(const std::string& text) {
  try {
    const std::string line = "value = " + text;
    if (check_toml_text(line)) throw std::runtime_error("refused before parsing");
    std::istringstream in(line);
    const auto document = toml::parse(in, "--set");
    const auto& table = document.as_table();
    if (table.size() == 1 && table.count("value")) return table.at("value");
  } catch (const std::exception&) {
    // not TOML: read as bare text below
  }
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    toml::array words;
    std::istringstream in(text.substr(1, text.size() - 2));
    for (std::string word; std::getline(in, word, ',');) {
      word = trim(word);
      if (word.size() >= 2 && (word.front() == '"' || word.front() == '\'') &&
          word.back() == word.front())
        word = word.substr(1, word.size() - 2);
      if (!word.empty()) words.push_back(toml::value(word));
    }
    return toml::value(std::move(words));
  }
  return toml::value(text);
}

Layer command_line_layer(const std::vector<std::string>& overrides) {
  Layer layer{Origin::command_line, {}, {}, {}};
  const Place place{std::string(command_line_source), 0};
  for (const auto& argument : overrides) {
    const auto equals = argument.find('=');
    const std::string key = trim(std::string_view(argument).substr(0, equals));
    if (equals == std::string::npos || key.empty()) {
      layer.issues.push_back({place.source, 0, "",
                              "--set " + argument +
                                  ": expected section.key=value, e.g. "
                                  "--set evolution.population=50"});
      continue;
    }
    const std::string text = trim(std::string_view(argument).substr(equals + 1));
    layer.entries[key] = LayerEntry{parse_override_value(text), text, place};  // last one wins
  }
  return layer;
}

// Unknown sections (reported once each) and unknown keys, with the closest valid name.
void check_names(Layer& layer) {
  const auto& known = known_keys();
  std::set<std::string> reported;
  const auto unknown_section = [&](const std::string& section, const Place& place) {
    if (reported.insert(section).second)
      layer.issues.push_back(
          {place.source, place.line, section, "unknown section" + section_suggestion(section)});
  };
  for (const auto& [path, place] : layer.tables)
    if (!known.has_section(path) && !known.encloses_section(path)) unknown_section(path, place);
  for (const auto& [path, entry] : layer.entries) {
    if (path == "preset" || known.has_key(path)) continue;
    const auto [section, key] = split_key(path);
    if (section.empty() && known.has_section(path)) {
      layer.issues.push_back({entry.place.source, entry.place.line, path,
                              "expected a table [" + path + "], got " + describe(entry.value)});
    } else if (section.empty()) {
      layer.issues.push_back(
          {entry.place.source, entry.place.line, path,
           "unknown key: parameters belong in a section" + key_suggestion(section, key)});
    } else if (!known.has_section(section)) {
      unknown_section(section, entry.place);
    } else {
      layer.issues.push_back({entry.place.source, entry.place.line, path,
                              "unknown key" + key_suggestion(section, key)});
    }
  }
}

// The value of an entry as the field reads it: a field taking text reads --set's text as given
// when it is not a TOML string (`--set experiment.name=2024`).
template <class Field>
toml::value field_value(const LayerEntry& entry) {
  if constexpr (takes_bare_text<Field>)
    if (entry.bare_text && !entry.value.is_string()) return toml::value(*entry.bare_text);
  return entry.value;
}

template <class Field>
void read_entry(Layer& layer, const std::string& key, const ParamInfo& info, Field& field,
                Origins& origins) {
  const auto it = layer.entries.find(key);
  if (it == layer.entries.end()) return;
  const LayerEntry& entry = it->second;
  if (auto error = decode(field_value<Field>(entry), info, field))
    layer.issues.push_back({entry.place.source, entry.place.line, key, *error});
  else
    origins[key] = layer.origin;
}

void apply(Layer& layer, JobParams& params, Origins& origins) {
  for_each_param(params, [&](const std::string& section, const ParamInfo& info, auto& field) {
    read_entry(layer, section + "." + std::string(info.key), info, field, origins);
  });
}

// Issues in file order, then the command line's, then the cross-field checks.
ResolvedJob resolve(const toml::value* document, const std::string& source, bool has_lines,
                    const std::vector<std::string>& overrides) {
  std::vector<Layer> layers;
  layers.push_back(file_layer(document, source, has_lines));
  layers.push_back(command_line_layer(overrides));
  for (auto& layer : layers) check_names(layer);

  ResolvedJob job;
  job.source = source;
  Preset preset = Preset::paper;
  job.origins["preset"] = Origin::preset;
  for (auto& layer : layers) read_entry(layer, "preset", preset_key_info, preset, job.origins);
  job.params = job_params(preset);
  for (const auto& key : known_keys().keys) job.origins[key] = Origin::preset;
  for (auto& layer : layers) apply(layer, job.params, job.origins);

  std::vector<JobIssue> issues;
  for (auto& layer : layers) {
    std::stable_sort(layer.issues.begin(), layer.issues.end(),
                     [](const JobIssue& a, const JobIssue& b) { return a.line < b.line; });
    issues.insert(issues.end(), layer.issues.begin(), layer.issues.end());
  }
  for (auto& message : job.params.validate()) issues.push_back({source, 0, "", std::move(message)});
  if (!issues.empty()) throw JobFileError(source, std::move(issues));
  return job;
}

std::string indented(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '\n' ? std::string("\n    ") : std::string(1, c);
  return out;
}

}  // namespace

ResolvedJob parse_job(std::string_view toml_text, const std::string& source,
                      const std::vector<std::string>& overrides) {
  if (const auto problem = check_toml_text(toml_text))
    throw JobFileError(source, {{source, problem->line, "", problem->reason}});
  toml::value document;
  try {
    std::istringstream in{std::string(toml_text)};
    document = toml::parse(in, source);
  } catch (const toml::exception& e) {
    throw JobFileError(source, {{source, static_cast<int>(e.location().line()), "",
                                 "TOML syntax error: " + indented(e.what())}});
  }
  return resolve(&document, source, true, overrides);
}

ResolvedJob load_job(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const std::string source = path.string();
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw JobFileError(source, {{source, 0, "",
                                 "is a directory, not a job file (give the path of a .toml "
                                 "file)"}});
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw JobFileError(source, {{source, 0, "",
                                 std::string("cannot read the job file: ") +
                                     std::strerror(errno ? errno : ENOENT)}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_job(text.str(), source, overrides);
}

std::vector<std::string> job_keys() {
  std::vector<std::string> keys{"preset"};
  const auto& known = known_keys().keys;
  keys.insert(keys.end(), known.begin(), known.end());
  return keys;
}

JobParams job_from_json(std::string_view json_text, const std::string& source) {
  nlohmann::ordered_json json;
  try {
    json = nlohmann::ordered_json::parse(json_text);
  } catch (const nlohmann::ordered_json::exception& e) {
    throw JobFileError(source, {{source, 0, "", std::string("invalid JSON: ") + e.what()}});
  }
  if (!json.is_object())
    throw JobFileError(source, {{source, 0, "", "expected a JSON object of sections"}});
  // Files written before model revisions existed carry none: they are revision 1.
  int revision = 1;
  if (json.contains(kModelRevisionKey)) {
    const auto& value = json[kModelRevisionKey];
    if (!value.is_number_integer())
      throw JobFileError(source, {{source, 0, kModelRevisionKey, "must be an integer"}});
    revision = value.get<int>();
    json.erase(kModelRevisionKey);
  }
  const toml::value document = from_json(json);
  JobParams params = resolve(&document, source, false, {}).params;
  params.model_revision = revision;
  return params;
}

}  // namespace benthic
